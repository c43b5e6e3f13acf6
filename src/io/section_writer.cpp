// Cross-section outputs (see header).
#include "ringsim/io/section_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "ringsim/io/atomic_file.hpp"

namespace ringsim::io {
namespace {

// VTK cell types: 9 = VTK_QUAD, 23 = VTK_QUADRATIC_QUAD (corners, then the
// mid-sides in the same order as section::Mesh).
constexpr int kVtkQuad = 9, kVtkQuadraticQuad = 23;

void Array(std::ostringstream& os, const char* name, int components, const std::vector<double>& v) {
  os << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"" << components
     << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) os << (i % 6 ? " " : "          ") << v[i] << (i % 6 == 5 ? "\n" : "");
  os << "\n        </DataArray>\n";
}

}  // namespace

std::string SectionVtu(const section::SectionModel& model, const section::SectionResult& r) {
  const section::Mesh& m = model.mesh();
  const int npe = section::NodesPerElement(m.type);
  std::ostringstream os;
  os.precision(10);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << m.nodes.size() << "\" NumberOfCells=\""
     << m.elements.size() << "\">\n      <Points>\n";
  std::vector<double> pts;
  for (const auto& x : m.nodes) pts.insert(pts.end(), {x.r * 1e3, x.z * 1e3, 0.0});
  Array(os, "position_mm", 3, pts);
  os << "      </Points>\n      <PointData Vectors=\"displacement_m\" Scalars=\"von_mises_Pa\">\n";
  std::vector<double> u, s, e;
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    u.insert(u.end(), {r.u_r_m[i], r.u_z_m[i], 0.0});
    const auto& t = r.stress[i];
    s.insert(s.end(), {t.rr, t.zz, t.tt, t.rz});
    const auto& g = r.strain[i];
    e.insert(e.end(), {g.rr, g.zz, g.tt, g.rz});
  }
  Array(os, "displacement_m", 3, u);
  Array(os, "stress_rr_zz_tt_rz_Pa", 4, s);
  Array(os, "strain_rr_zz_tt_grz", 4, e);
  Array(os, "von_mises_Pa", 1, r.von_mises_Pa);
  os << "      </PointData>\n      <CellData Scalars=\"material\">\n";
  std::vector<double> mat(m.material.begin(), m.material.end());
  Array(os, "material", 1, mat);
  Array(os, "von_mises_centre_Pa", 1, r.element_von_mises_Pa);
  os << "      </CellData>\n      <Cells>\n"
     << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& el : m.elements) {
    os << "         ";
    for (int k = 0; k < npe; ++k) os << ' ' << el[k];
    os << '\n';
  }
  os << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n         ";
  for (std::size_t k = 1; k <= m.elements.size(); ++k) os << ' ' << k * npe << (k % 20 ? "" : "\n         ");
  os << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n         ";
  const int type = m.type == section::ElementType::kQuad8 ? kVtkQuadraticQuad : kVtkQuad;
  for (std::size_t k = 1; k <= m.elements.size(); ++k) os << ' ' << type << (k % 40 ? "" : "\n         ");
  os << "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return os.str();
}

void WriteSectionOutputs(const std::string& dir, const section::SectionModel& model,
                         const section::SectionResult& r, const std::string& summary_json) {
  std::filesystem::create_directories(dir);
  const section::Mesh& m = model.mesh();
  WriteFileAtomically(dir + "/section.vtu", SectionVtu(model, r));
  std::ostringstream nodes;
  nodes.precision(10);
  nodes << "r_m,z_m,u_r_m,u_z_m,sigma_rr_Pa,sigma_zz_Pa,sigma_tt_Pa,tau_rz_Pa,von_mises_Pa\n";
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const auto& s = r.stress[i];
    nodes << m.nodes[i].r << ',' << m.nodes[i].z << ',' << r.u_r_m[i] << ',' << r.u_z_m[i] << ',' << s.rr << ','
          << s.zz << ',' << s.tt << ',' << s.rz << ',' << r.von_mises_Pa[i] << '\n';
  }
  WriteFileAtomically(dir + "/section_nodes.csv", nodes.str());
  std::ostringstream itf;
  itf.precision(10);
  itf << "z_m,u_r_m,u_z_m,normal_Pa,shear_Pa\n";
  for (const auto& p : r.interface)
    itf << p.z_m << ',' << p.u_r_m << ',' << p.u_z_m << ',' << p.normal_Pa << ',' << p.shear_Pa << '\n';
  WriteFileAtomically(dir + "/section_interface.csv", itf.str());
  if (!summary_json.empty()) WriteFileAtomically(dir + "/section.json", summary_json);
}

}  // namespace ringsim::io
