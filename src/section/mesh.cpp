// Structured meshes of the ring cross-section (see header).
#include "ringsim/section/mesh.hpp"

#include <cassert>
#include <cmath>

namespace ringsim::section {

int NodesPerElement(ElementType type) { return type == ElementType::kQuad8 ? 8 : 4; }

std::vector<double> GradedLines(double a, double b, int n, double grading, bool toward_b) {
  assert(n >= 1 && grading >= 1.0);
  // Sizes q^k, k = 0..n−1, with q^(n−1) = 1/grading (shrinking along k).
  const double q = n > 1 ? std::pow(1.0 / grading, 1.0 / (n - 1)) : 1.0;
  std::vector<double> size(n);
  double total = 0.0;
  for (int k = 0; k < n; ++k) total += size[k] = std::pow(q, k);
  std::vector<double> lines(n + 1);
  lines[0] = a;
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    s += size[toward_b ? k : n - 1 - k];
    lines[k + 1] = a + (b - a) * s / total;
  }
  lines[n] = b;
  return lines;
}

Mesh BuildStructuredMesh(const std::vector<double>& r_lines, const std::vector<double>& z_lines,
                         const std::vector<int>& column_material, ElementType type) {
  assert(r_lines.size() >= 2 && z_lines.size() >= 2 && column_material.size() + 1 == r_lines.size());
  Mesh m;
  m.type = type;
  m.r_lines = r_lines;
  m.z_lines = z_lines;
  const int nr = m.elements_r(), nz = m.elements_z();
  const bool quad8 = type == ElementType::kQuad8;
  const int step = quad8 ? 2 : 1;
  m.grid_nr = step * nr + 1;
  m.grid_nz = step * nz + 1;
  m.grid_id.assign(static_cast<std::size_t>(m.grid_nr) * m.grid_nz, -1);
  auto coord = [&](const std::vector<double>& lines, int i) {
    if (!quad8) return lines[i];
    return i % 2 == 0 ? lines[i / 2] : 0.5 * (lines[i / 2] + lines[i / 2 + 1]);
  };
  for (int j = 0; j < m.grid_nz; ++j)
    for (int i = 0; i < m.grid_nr; ++i) {
      if (quad8 && i % 2 == 1 && j % 2 == 1) continue;  // element centre
      m.grid_id[static_cast<std::size_t>(j) * m.grid_nr + i] = static_cast<int>(m.nodes.size());
      m.nodes.push_back({coord(r_lines, i), coord(z_lines, j)});
    }
  m.elements.reserve(static_cast<std::size_t>(nr) * nz);
  for (int ez = 0; ez < nz; ++ez)
    for (int er = 0; er < nr; ++er) {
      const int i = step * er, j = step * ez;
      std::array<int, 8> e{};
      e.fill(-1);
      e[0] = m.GridId(i, j);
      e[1] = m.GridId(i + step, j);
      e[2] = m.GridId(i + step, j + step);
      e[3] = m.GridId(i, j + step);
      if (quad8) {
        e[4] = m.GridId(i + 1, j);
        e[5] = m.GridId(i + 2, j + 1);
        e[6] = m.GridId(i + 1, j + 2);
        e[7] = m.GridId(i, j + 1);
      }
      m.elements.push_back(e);
      m.material.push_back(column_material[er]);
    }
  return m;
}

std::vector<int> Mesh::FaceNodes(Face face) const {
  std::vector<int> ids;
  switch (face) {
    case Face::kBottom:
    case Face::kTop: {
      const int j = face == Face::kBottom ? 0 : grid_nz - 1;
      for (int i = 0; i < grid_nr; ++i) ids.push_back(GridId(i, j));
      break;
    }
    case Face::kInner:
    case Face::kOuter: {
      const int i = face == Face::kInner ? 0 : grid_nr - 1;
      for (int j = 0; j < grid_nz; ++j) ids.push_back(GridId(i, j));
      break;
    }
  }
  return ids;
}

std::vector<std::vector<int>> Mesh::FaceEdges(Face face) const {
  const std::vector<int> ids = FaceNodes(face);
  const int per = type == ElementType::kQuad8 ? 2 : 1;
  std::vector<std::vector<int>> edges;
  for (std::size_t k = 0; k + per < ids.size(); k += per) {
    std::vector<int> e(ids.begin() + k, ids.begin() + k + per + 1);
    edges.push_back(std::move(e));
  }
  return edges;
}

std::vector<int> Mesh::ColumnNodes(int column) const {
  const int i = (type == ElementType::kQuad8 ? 2 : 1) * column;
  std::vector<int> ids;
  for (int j = 0; j < grid_nz; ++j) ids.push_back(GridId(i, j));
  return ids;
}

}  // namespace ringsim::section
