#include "model/model_reseal.h"

#include <cstdint>
#include <cstring>

#include "model/model_format.h"
#include "model/xxhash64.h"

namespace mnk::test {

namespace {

using namespace mnk::model;

template <class T>
T get(const std::string& b, std::uint64_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}
template <class T>
void put(std::string& b, std::uint64_t at, T v) {
  std::memcpy(&b[static_cast<std::size_t>(at)], &v, sizeof v);
}

bool table_inside(const std::string& b, std::uint64_t* table, std::uint64_t* count, std::uint64_t* entry_size) {
  if (b.size() < kHeaderSize) return false;
  *count = get<std::uint32_t>(b, header_at::kSectionCount);
  *entry_size = get<std::uint32_t>(b, header_at::kEntrySize);
  *table = get<std::uint64_t>(b, header_at::kTableOffset);
  return *table <= b.size() && *count * *entry_size <= b.size() - *table;
}

}  // namespace

void reseal(std::string& b) {
  if (b.size() < kHeaderSize) return;
  std::uint64_t table, count, entry_size;
  if (table_inside(b, &table, &count, &entry_size))
    put<std::uint64_t>(b, header_at::kTableHash, xxh64(b.data() + table, count * entry_size));
  const std::uint64_t header_size = get<std::uint32_t>(b, header_at::kHeaderSize);
  if (header_size >= kHeaderSize && header_size <= b.size())
    put<std::uint64_t>(b, header_size - 8, xxh64(b.data(), header_size - 8));
}

void reseal_all(std::string& b) {
  std::uint64_t table, count, entry_size;
  if (table_inside(b, &table, &count, &entry_size) && entry_size >= kEntrySize) {
    for (std::uint64_t i = 0; i < count; ++i) {
      const std::uint64_t e = table + i * entry_size;
      const auto offset = get<std::uint64_t>(b, e + entry_at::kOffset);
      const auto size = get<std::uint64_t>(b, e + entry_at::kSize);
      if (offset <= b.size() && size <= b.size() - offset)
        put<std::uint64_t>(b, e + entry_at::kHash, xxh64(b.data() + offset, size));
    }
  }
  reseal(b);
}

}  // namespace mnk::test
