#pragma once
// Outputs of a cross-section analysis (docs/formats.md, "Cross-section
// outputs"): section.vtu (VTK XML unstructured grid for ParaView: nodal
// displacement, stress, strain, von Mises; element material and von Mises),
// section_nodes.csv and section_interface.csv (for tools/plot_section.py),
// and the summary JSON given by the caller. All written atomically.
#include <string>

#include "ringsim/section/section.hpp"

namespace ringsim::io {

/// The VTU document (positions in mm: x = r, y = z; fields in SI).
std::string SectionVtu(const section::SectionModel& model, const section::SectionResult& result);

/// Writes section.vtu, section_nodes.csv, section_interface.csv and, when
/// `summary_json` is not empty, section.json into `dir` (created if missing).
void WriteSectionOutputs(const std::string& dir, const section::SectionModel& model,
                         const section::SectionResult& result, const std::string& summary_json);

}  // namespace ringsim::io
