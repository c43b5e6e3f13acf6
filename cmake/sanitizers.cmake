# Turns RINGSIM_SANITIZE (a list of sanitizer names, or ON/OFF) into compile
# and link options on ringsim_warnings, which every target links, and, with
# RINGSIM_BUILD_FUZZERS, adds libFuzzer's coverage instrumentation to them.
set(ringsim_sanitizers "${RINGSIM_SANITIZE}")
if(ringsim_sanitizers STREQUAL "ON" OR ringsim_sanitizers STREQUAL "TRUE")
  set(ringsim_sanitizers address undefined)
elseif(ringsim_sanitizers STREQUAL "OFF" OR ringsim_sanitizers STREQUAL "FALSE" OR ringsim_sanitizers STREQUAL "")
  set(ringsim_sanitizers "")
endif()

set(ringsim_known_sanitizers address undefined leak)
foreach(name IN LISTS ringsim_sanitizers)
  if(NOT name IN_LIST ringsim_known_sanitizers)
    message(FATAL_ERROR "RINGSIM_SANITIZE: '${name}' is not one of ${ringsim_known_sanitizers}")
  endif()
endforeach()

if(RINGSIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RINGSIM_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for libFuzzer in every object; the fuzz targets link
  # the fuzzer runtime (fuzz/CMakeLists.txt). ASan catches memory errors.
  if(NOT "address" IN_LIST ringsim_sanitizers)
    list(APPEND ringsim_sanitizers address)
  endif()
  list(APPEND ringsim_sanitizers fuzzer-no-link)
endif()

if(ringsim_sanitizers)
  list(JOIN ringsim_sanitizers "," ringsim_sanitize_flag)
  message(STATUS "ringsim: -fsanitize=${ringsim_sanitize_flag}")
  target_compile_options(ringsim_warnings INTERFACE
    -fsanitize=${ringsim_sanitize_flag} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ringsim_warnings INTERFACE -fsanitize=${ringsim_sanitize_flag} -fno-sanitize-recover=all)
endif()
