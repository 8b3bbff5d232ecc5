// A row-major float32 matrix that is either held as decoded values or decoded from float16
// data (in place in a model file) the first time it is used; values read from a file are
// held in huge pages (model/huge_page_buffer.h), which a fresh process fills without a page
// fault per 4 KiB. A model's sample basis is 8
// million float16 values: decoding it when the model is opened took most of the open (32 MB of
// new memory written, docs/model-format.md), although a host may open a model only to list
// it, measure with its tape or check a request. Decoding on first use moves that cost to the
// first body, and puts the values in huge pages (model/huge_page_buffer.h).
//
// Thread-safe: any number of threads may call matrix() at once (the model is shared by the
// synthesizers of several threads); the first call decodes, the others wait for it. Copies
// share the values.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>

namespace mnk::model {

using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class LazyFloatMatrix {
 public:
  using ConstMap = Eigen::Map<const RowMatrixXf, Eigen::AlignedMax>;

  LazyFloatMatrix();  // 0 by 0
  explicit LazyFloatMatrix(RowMatrixXf values);
  // rows x cols float16 values (row-major) at `halves`, which `owner` keeps valid until they are
  // decoded (it is released then). The caller has verified them (their section's checksum).
  static LazyFloatMatrix from_float16(const std::uint16_t* halves, Eigen::Index rows, Eigen::Index cols,
                                      std::shared_ptr<const void> owner);
  // A copy of rows x cols float32 values (row-major), in huge pages.
  static LazyFloatMatrix copy_of(const float* values, Eigen::Index rows, Eigen::Index cols);

  Eigen::Index rows() const noexcept;
  Eigen::Index cols() const noexcept;
  // The values, decoded first if they are not yet (std::bad_alloc when memory runs out); valid
  // while this matrix or a copy of it lives.
  ConstMap matrix() const;
  // Whether matrix() would return without decoding (tests, benchmarks).
  bool decoded() const noexcept;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace mnk::model
