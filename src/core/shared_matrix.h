// An immutable dense matrix that is an Eigen::Map over values someone keeps alive: either its
// own values (shared by every copy) or values in place in bytes another object owns, such as a
// model file's payload (model/model_file.h retain_bytes()). A loaded shape model uses its
// matrices where the file holds them instead of copying them: each copy of a fresh 1 MB
// matrix costs ~250 first touches of new 4 KiB pages, 10-16 us each on the machines measured,
// and most of the first open of a model went there (docs/model-format.md, Performance).
//
// It is an Eigen::Map<const M> (Eigen's default Unaligned map: the values need only the
// scalar's own alignment), so it goes wherever a const matrix expression or an
// Eigen::Ref<const M> does. Beware of `const M&` parameters: binding one to a SharedMatrix
// makes a temporary copy.
//
// Lifetime: the values stay valid as long as any SharedMatrix over them lives (the owner is
// held by shared pointer). Thread safety: immutable; copies may be used from any thread.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <new>
#include <stdexcept>
#include <utility>

namespace mnk {

template <class PlainMatrix>
class SharedMatrix : public Eigen::Map<const PlainMatrix> {
 public:
  using Plain = PlainMatrix;
  using Scalar = typename PlainMatrix::Scalar;
  using Map = Eigen::Map<const PlainMatrix>;

  // Empty (0 rows; a fixed column count stays as the type says).
  SharedMatrix() noexcept : Map(nullptr, 0, PlainMatrix::ColsAtCompileTime > 0 ? PlainMatrix::ColsAtCompileTime : 0) {}

  // Owns these values (moved in, or evaluated from any expression); copies share them.
  SharedMatrix(PlainMatrix values) : SharedMatrix(std::make_shared<const PlainMatrix>(std::move(values))) {}
  template <class Derived>
  SharedMatrix(const Eigen::EigenBase<Derived>& values) : SharedMatrix(PlainMatrix(values.derived())) {}

  // rows x cols values in PlainMatrix's storage order at `data`, which `owner` keeps valid.
  // std::invalid_argument when data is not aligned for Scalar (or null with a non-empty shape).
  static SharedMatrix view(const Scalar* data, Eigen::Index rows, Eigen::Index cols, std::shared_ptr<const void> owner) {
    if ((rows != 0 && cols != 0 && !data) || reinterpret_cast<std::uintptr_t>(data) % alignof(Scalar) != 0)
      throw std::invalid_argument("SharedMatrix::view: the values are not aligned for their scalar type");
    return SharedMatrix(data, rows, cols, std::move(owner));
  }

  SharedMatrix(const SharedMatrix& other) noexcept : Map(other.data(), other.rows(), other.cols()), owner_(other.owner_) {}
  SharedMatrix(SharedMatrix&& other) noexcept : Map(other.data(), other.rows(), other.cols()), owner_(std::move(other.owner_)) {
    other.reseat(nullptr, 0, empty_cols());
  }
  SharedMatrix& operator=(const SharedMatrix& other) noexcept {
    if (this != &other) {
      owner_ = other.owner_;
      reseat(other.data(), other.rows(), other.cols());
    }
    return *this;
  }
  SharedMatrix& operator=(SharedMatrix&& other) noexcept {
    if (this != &other) {
      owner_ = std::move(other.owner_);
      reseat(other.data(), other.rows(), other.cols());
      other.reseat(nullptr, 0, empty_cols());
    }
    return *this;
  }
  ~SharedMatrix() = default;

  // Whatever keeps the values valid (an owned PlainMatrix, or the bytes viewed); null when empty.
  const std::shared_ptr<const void>& owner() const noexcept { return owner_; }

 private:
  explicit SharedMatrix(std::shared_ptr<const PlainMatrix> own)
      : Map(own->data(), own->rows(), own->cols()), owner_(std::move(own)) {}
  SharedMatrix(const Scalar* data, Eigen::Index rows, Eigen::Index cols, std::shared_ptr<const void> owner)
      : Map(data, rows, cols), owner_(std::move(owner)) {}

  static constexpr Eigen::Index empty_cols() {
    return PlainMatrix::ColsAtCompileTime > 0 ? PlainMatrix::ColsAtCompileTime : 0;
  }
  // Points the map elsewhere: Eigen's documented way to change what a Map views.
  void reseat(const Scalar* data, Eigen::Index rows, Eigen::Index cols) noexcept {
    Map* self = this;
    self->~Map();
    new (self) Map(data, rows, cols);
  }

  std::shared_ptr<const void> owner_;
};

}  // namespace mnk
