// FrictionTraceCsv: a friction trace in the measurement format that
// LoadFrictionTrace reads (measurements/README.md, "File format").
#include <sstream>

#include "ringsim/io/measurement.hpp"
#include "toml_section.hpp"

namespace ringsim::io {

std::string FrictionTraceCsv(const FrictionTrace& trace, const std::vector<std::string>& comment) {
  std::ostringstream out;
  for (const auto& [key, value] : trace.metadata) out << "# " << key << " = " << value << '\n';
  for (const auto& line : comment) out << "# " << line << '\n';
  const bool sigma = !trace.sigma_N.empty();
  out << "crank_deg,friction_N" << (sigma ? ",sigma_N" : "") << '\n';
  for (std::size_t i = 0; i < trace.crank_deg.size(); ++i) {
    out << detail::FormatNumber(trace.crank_deg[i]) << ',' << detail::FormatNumber(trace.friction_N[i]);
    if (sigma) out << ',' << detail::FormatNumber(trace.sigma_N[i]);
    out << '\n';
  }
  return out.str();
}

}  // namespace ringsim::io
