// A small model file with one section of every kind, and helpers to edit files in tests.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

#include "model/model_reseal.h"
#include "model/model_writer.h"

namespace mnk::test {

// Template-like arrays (f64 vertices, i32 faces), f32/f16/q16 sample data, text and key-value
// metadata; a few KB, so tests can afford to corrupt every byte.
model::ModelWriter small_model_writer();

template <class T>
void poke(std::string& bytes, std::size_t at, T v) {
  std::memcpy(&bytes[at], &v, sizeof v);
}
template <class T>
T peek(const std::string& bytes, std::size_t at) {
  T v;
  std::memcpy(&v, &bytes[at], sizeof v);
  return v;
}

// A path in the build's temporary folder, unique per test.
std::string temp_path(const std::string& leaf);

}  // namespace mnk::test
