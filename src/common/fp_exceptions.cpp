// Issue 9, part 4: floating-point traps in debug builds (fp_exceptions.hpp).
#include "ringsim/common/fp_exceptions.hpp"

#include <cfenv>
#include <cstdlib>
#include <cstring>

namespace ringsim {

bool FloatingPointExceptionsByDefault() {
#ifdef NDEBUG
  return false;
#else
  return true;
#endif
}

bool EnableFloatingPointExceptions() {
  bool want = FloatingPointExceptionsByDefault();
  if (const char* env = std::getenv("RINGSIM_FP_EXCEPTIONS")) want = std::strcmp(env, "0") != 0 && env[0] != '\0';
  if (!want) return false;
#if defined(__GLIBC__)
  // Flags raised before main (static initialisers of libraries) are not ours.
  std::feclearexcept(FE_ALL_EXCEPT);
  return feenableexcept(FE_INVALID | FE_DIVBYZERO) != -1;
#else
  return false;
#endif
}

}  // namespace ringsim
