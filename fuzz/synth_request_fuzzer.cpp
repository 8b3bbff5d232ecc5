// libFuzzer target of the synthesis request, through the C API on the committed default model
// (or $MANIKIN_FUZZ_MODEL). The input bytes choose a request: its struct version, gender,
// completion, blend and knobs (valid, out of range, or raw), and a subset of items (known ids,
// "gender", unknown, empty or NULL ids, repeats) with values that are in range, at the range's
// ends, NaN, +-inf, huge, denormal, -0 or raw bit patterns.
//
// Invariants: mnk_synth_generate either succeeds or returns one of the codes the header
// documents for a bad request, with a message; it never crashes, never reports an internal
// error, and a body it returns has a finite mesh and finite achieved values for the items
// measured OK.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "manikin/manikin.h"

namespace {

struct Model {
  mnk_model* model = nullptr;
  mnk_synth* synth = nullptr;
  std::vector<std::string> ids;
  std::vector<double> min[2], max[2];
};

const Model& model() {
  static const Model m = [] {
    Model m;
    const char* env = std::getenv("MANIKIN_FUZZ_MODEL");
    const std::string path = env && *env ? env : MANIKIN_FUZZ_DEFAULT_MODEL;
    if (mnk_model_open(&m.model, path.c_str(), nullptr) != MNK_OK || mnk_synth_new(&m.synth, m.model) != MNK_OK) {
      std::fprintf(stderr, "synth_request_fuzzer: cannot open %s: %s\n", path.c_str(), mnk_error_last()->message);
      std::abort();
    }
    for (std::size_t k = 0; k < mnk_model_item_count(m.model); ++k) {
      char id[128];
      size_t needed = 0;
      if (mnk_model_item_id(m.model, k, id, sizeof id, &needed) != MNK_OK) std::abort();
      m.ids.emplace_back(id);
      for (int g = 0; g < 2; ++g) {
        double lo = 0, hi = 0;
        if (mnk_model_item_range(m.model, g, id, &lo, &hi) != MNK_OK) std::abort();
        m.min[g].push_back(lo);
        m.max[g].push_back(hi);
      }
    }
    return m;
  }();
  return m;
}

// Reads the input a byte or a value at a time; past its end, zeros.
class Bytes {
 public:
  Bytes(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
  template <class T>
  T raw() {
    T v{};
    unsigned char b[sizeof(T)];
    for (auto& c : b) c = byte();
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

 private:
  const uint8_t* d_;
  size_t n_, i_ = 0;
};

double special(Bytes& in, double lo, double hi) {
  const uint8_t kind = in.byte();
  switch (kind % 16) {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return std::numeric_limits<double>::max();
    case 4: return -std::numeric_limits<double>::max();
    case 5: return std::numeric_limits<double>::denorm_min();
    case 6: return -0.0;
    case 7: return lo;
    case 8: return hi;
    case 9: return in.raw<double>();
    case 10: return lo - (hi - lo) * in.byte() / 255.0;  // below the range, up to its width
    case 11: return hi + (hi - lo) * in.byte() / 255.0;
    default: return lo + (hi - lo) * in.byte() / 255.0;  // inside the range (most requests)
  }
}

bool documented_failure(int rc) {
  return rc == MNK_EINVAL || rc == MNK_ENOTFOUND || rc == MNK_ERANGE || rc == MNK_EVERSION;
}

void check_body(const mnk_body* body) {
  mnk_mesh* mesh = nullptr;
  if (mnk_body_mesh(&mesh, body) != MNK_OK) std::abort();
  size_t needed = 0;
  mnk_mesh_vertices(mesh, nullptr, 0, &needed);
  std::vector<double> v(needed);
  if (mnk_mesh_vertices(mesh, v.data(), v.size(), &needed) != MNK_OK) std::abort();
  for (double x : v)
    if (!std::isfinite(x)) std::abort();
  mnk_mesh_free(mesh);
  for (size_t k = 0; k < mnk_body_item_count(body); ++k) {
    mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
    if (mnk_body_item(body, k, &info) != MNK_OK || !info.id || !info.message) std::abort();
    if (info.status == MNK_ITEM_OK && !std::isfinite(info.achieved)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const Model& m = model();
  Bytes in(data, size);
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  const uint8_t head = in.byte();
  if (head % 16 == 0) req.version = in.raw<uint32_t>();  // wrong versions, now and then
  req.gender = head & 0x10 ? (head & 0x20 ? in.raw<int>() : MNK_GENDER_MALE) : MNK_GENDER_FEMALE;
  if (head & 0x40) req.completion = in.byte() % 3 == 2 ? in.raw<int>() : MNK_COMPLETION_LOCAL_AVERAGE;
  if (head & 0x80) req.blend = in.byte() % 3 == 2 ? in.raw<int>() : MNK_BLEND_LINEAR;
  const uint8_t knobs = in.byte();
  // Refinement multiplies the cost of a body: usually off, so that a run tries many requests.
  req.refine_iterations = knobs % 4 == 0 ? static_cast<int>(in.byte() % 13) - 1 : 0;
  if (knobs & 0x04) req.refine_tolerance = special(in, 0, 1);
  if (knobs & 0x08) req.extrapolation = special(in, 0, 0.5);

  const int g = req.gender == MNK_GENDER_MALE ? 1 : 0;
  const size_t count = in.byte() % 12;
  std::vector<std::string> ids;  // owns the strings the items point at
  ids.reserve(count);
  std::vector<mnk_synth_item> items;
  for (size_t k = 0; k < count; ++k) {
    const uint8_t which = in.byte();
    double lo = 0, hi = 1;
    if (which < 224 && !m.ids.empty()) {
      const size_t i = which % m.ids.size();  // repeats happen: duplicated ids
      ids.push_back(m.ids[i]);
      lo = m.min[g][i];
      hi = m.max[g][i];
    } else {
      static const char* const odd[] = {"gender", "", "tail_length", "Stature", "stature ", "age\xff"};
      ids.emplace_back(odd[which % (sizeof odd / sizeof *odd)]);
    }
    items.push_back({which == 255 ? nullptr : ids.back().c_str(), special(in, lo, hi)});
  }
  req.items = items.empty() ? nullptr : items.data();
  req.item_count = items.size();
  if (knobs & 0x10 && !items.empty()) req.items = nullptr;  // a count without items

  mnk_body* body = nullptr;
  const int rc = mnk_synth_generate(&body, m.synth, &req);
  if (rc == MNK_OK) {
    if (!body) std::abort();
    check_body(body);
    mnk_body_free(body);
  } else {
    if (body) std::abort();
    const char* message = mnk_error_last()->message;
    if (!documented_failure(rc) || !message || !*message) {
      std::fprintf(stderr, "synth_request_fuzzer: status %d (%s): %s\n", rc, mnk_strerror(rc), message);
      std::abort();
    }
  }
  return 0;
}
