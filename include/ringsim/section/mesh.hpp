#pragma once
// Structured quadrilateral meshes of a rectangular ring cross-section in the
// (r, z) half-plane of an axisymmetric body (docs/theory.md, "Cross-section
// FE"). r is the distance from the cylinder axis, z the axial coordinate.
#include <array>
#include <string>
#include <vector>

namespace ringsim::section {

/// Quadrilateral element family. Node order: corners counter-clockwise
/// (ξ,η) = (−1,−1), (1,−1), (1,1), (−1,1); for kQuad8 then the mid-sides
/// (0,−1), (1,0), (0,1), (−1,0) (serendipity).
enum class ElementType { kQuad4, kQuad8 };

/// The four faces of the rectangle. Coordinates along a face: r on kBottom
/// and kTop, z on kInner and kOuter.
enum class Face { kBottom, kTop, kInner, kOuter };

int NodesPerElement(ElementType type);

struct Node {
  double r = 0.0;  ///< radius [m]
  double z = 0.0;  ///< axial position [m]
};

struct Mesh {
  ElementType type = ElementType::kQuad8;
  std::vector<Node> nodes;
  std::vector<std::array<int, 8>> elements;  ///< node ids (first 4 used by kQuad4)
  std::vector<int> material;                 ///< material index per element
  std::vector<double> r_lines, z_lines;      ///< element boundaries, increasing [m]
  /// Node id at fine-grid position (i, j), i along r, j along z: kQuad8 uses
  /// a grid of 2n+1 points per direction (element centres hold no node,
  /// id −1), kQuad4 one of n+1 points.
  std::vector<int> grid_id;
  int grid_nr = 0, grid_nz = 0;  ///< fine-grid points per direction

  int elements_r() const { return static_cast<int>(r_lines.size()) - 1; }
  int elements_z() const { return static_cast<int>(z_lines.size()) - 1; }
  int GridId(int i, int j) const { return grid_id[static_cast<std::size_t>(j) * grid_nr + i]; }
  /// Node ids on a face in order of increasing face coordinate.
  std::vector<int> FaceNodes(Face face) const;
  /// Element edges on a face: 2 (kQuad4) or 3 (kQuad8: end, mid, end) node
  /// ids each, in order of increasing face coordinate.
  std::vector<std::vector<int>> FaceEdges(Face face) const;
  /// Node ids on the grid line r = r_lines[column], bottom to top.
  std::vector<int> ColumnNodes(int column) const;
};

/// `n` intervals from a to b whose sizes shrink geometrically toward b when
/// `toward_b`, else toward a, the largest `grading` times the smallest
/// (grading = 1: uniform). Returns n + 1 increasing positions a … b.
std::vector<double> GradedLines(double a, double b, int n, double grading, bool toward_b);

/// A structured mesh on the tensor grid r_lines × z_lines; column c (between
/// r_lines[c] and r_lines[c+1]) gets material column_material[c].
Mesh BuildStructuredMesh(const std::vector<double>& r_lines, const std::vector<double>& z_lines,
                         const std::vector<int>& column_material, ElementType type);

}  // namespace ringsim::section
