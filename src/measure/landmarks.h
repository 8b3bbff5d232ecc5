// Named points on a body, defined once on the template topology so that every body with the
// same topology carries them: a surface point (face + barycentric coordinates) or a virtual
// point (an affine combination of vertices, e.g. a joint centre inside the body).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::measure {

struct Landmark {
  std::string id;                 // e.g. "acromion_l"; unique in its set
  int32_t face = -1;              // surface point: its face; -1 for a virtual point
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();  // surface point: barycentric coordinates
  // Position = sum of weight * V(vertex). A surface point has the face's three corners; a
  // virtual point any number of vertices with weights summing to 1.
  std::vector<std::pair<int32_t, double>> weights;
  std::string rule;               // how the point was placed (free text, documentation)
};

class LandmarkSet {
 public:
  LandmarkSet() = default;
  // Throws InvalidInputError on a duplicate id, an empty weight list or weights not summing to 1.
  explicit LandmarkSet(std::vector<Landmark> landmarks);

  std::size_t size() const { return landmarks_.size(); }
  const Landmark& operator[](std::size_t i) const { return landmarks_[i]; }
  const std::vector<Landmark>& all() const { return landmarks_; }
  // Index of `id`, or -1.
  int find(std::string_view id) const;
  // Index of `id`; throws NotFoundError naming the missing landmark.
  int index(std::string_view id) const;
  // Appends (same checks as the constructor).
  void add(Landmark landmark);

 private:
  std::vector<Landmark> landmarks_;
};

// A surface landmark on face f of F: fills face, bary and weights (corners of F(f)).
Landmark surface_landmark(std::string id, const MatrixX3i& F, int32_t face, const Eigen::Vector3d& bary,
                          std::string rule);

// The landmark file format (src/body/landmarks.csv): a '#' comment header, then
// `id,face,b0,b1,b2,rule` rows. F gives the corners of each face. Throws ParseError (with the
// line) on malformed rows and InvalidInputError when a face index is outside F.
LandmarkSet parse_landmarks_csv(std::string_view text, const MatrixX3i& F, std::string_view name);
std::string format_landmarks_csv(const LandmarkSet& set, std::string_view header_comment);

// Position of landmark i on a body with vertex positions V (#V by 3).
Eigen::Vector3d landmark_position(const Landmark& landmark, const MatrixX3d& V);

}  // namespace mnk::measure
