#include "gltf/gltf_reader.h"

#include <cstring>
#include <map>

#include "core/error.h"
#include "io/mesh_io.h"

namespace mnk::gltf {

namespace {

uint32_t u32_at(const std::string& s, std::size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

nlohmann::json parse_json(const std::string& text, const std::string& path) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(path + ": byte " + std::to_string(e.byte) + ": malformed JSON");
  }
}

}  // namespace

Document read_document(const std::string& path) {
  const std::string bytes = io::read_file_bytes(path);
  Document doc;
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) {
    if (bytes.size() < 20) throw ParseError(path + ": truncated .glb header");
    if (u32_at(bytes, 4) != 2) throw ParseError(path + ": glb version " + std::to_string(u32_at(bytes, 4)) + ", not 2");
    if (u32_at(bytes, 8) != bytes.size()) throw ParseError(path + ": glb length field does not match the file size");
    const std::size_t json_len = u32_at(bytes, 12);
    if (u32_at(bytes, 16) != 0x4E4F534A || 20 + json_len > bytes.size())
      throw ParseError(path + ": byte 12: the first chunk is not a JSON chunk inside the file");
    doc.json = parse_json(bytes.substr(20, json_len), path);
    const std::size_t bin_at = 20 + json_len;
    if (bin_at < bytes.size()) {
      if (bin_at + 8 > bytes.size()) throw ParseError(path + ": byte " + std::to_string(bin_at) + ": truncated chunk");
      const std::size_t bin_len = u32_at(bytes, bin_at);
      if (u32_at(bytes, bin_at + 4) != 0x004E4942 || bin_at + 8 + bin_len > bytes.size())
        throw ParseError(path + ": byte " + std::to_string(bin_at) + ": bad BIN chunk");
      doc.bin = bytes.substr(bin_at + 8, bin_len);
    }
  } else {
    doc.json = parse_json(bytes, path);
    const auto& buffers = doc.json.value("buffers", nlohmann::json::array());
    if (!buffers.empty() && buffers[0].contains("uri")) {
      const std::string uri = buffers[0]["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) throw FormatError(path + ": data URIs are not supported");
      const auto slash = path.find_last_of('/');
      doc.bin = io::read_file_bytes(slash == std::string::npos ? uri : path.substr(0, slash + 1) + uri);
    }
  }
  return doc;
}

std::vector<double> accessor_values(const Document& doc, int index) {
  static const std::map<std::string, int> kComponents = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
                                                         {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
  static const std::map<int, int> kSizes = {{5120, 1}, {5121, 1}, {5122, 2}, {5123, 2}, {5125, 4}, {5126, 4}};
  const auto& accessors = doc.json.at("accessors");
  if (index < 0 || static_cast<std::size_t>(index) >= accessors.size())
    throw ParseError("accessor " + std::to_string(index) + " does not exist");
  const auto& a = accessors[static_cast<std::size_t>(index)];
  const auto& view = doc.json.at("bufferViews").at(a.at("bufferView").get<std::size_t>());
  const int type = a.at("componentType").get<int>();
  const int components = kComponents.at(a.at("type").get<std::string>());
  const int size = kSizes.at(type);
  const std::size_t count = a.at("count").get<std::size_t>();
  const std::size_t stride = view.value("byteStride", static_cast<std::size_t>(components * size));
  const std::size_t begin = view.value("byteOffset", std::size_t{0}) + a.value("byteOffset", std::size_t{0});
  const std::size_t view_end = view.value("byteOffset", std::size_t{0}) + view.at("byteLength").get<std::size_t>();
  if (count > 0 && (begin + (count - 1) * stride + static_cast<std::size_t>(components * size) > view_end ||
                    view_end > doc.bin.size()))
    throw ParseError("accessor " + std::to_string(index) + " reaches past its buffer view or buffer");
  std::vector<double> out;
  out.reserve(count * static_cast<std::size_t>(components));
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c) {
      const char* p = doc.bin.data() + begin + i * stride + static_cast<std::size_t>(c * size);
      switch (type) {
        case 5120: { int8_t v; std::memcpy(&v, p, 1); out.push_back(v); break; }
        case 5121: { uint8_t v; std::memcpy(&v, p, 1); out.push_back(v); break; }
        case 5122: { int16_t v; std::memcpy(&v, p, 2); out.push_back(v); break; }
        case 5123: { uint16_t v; std::memcpy(&v, p, 2); out.push_back(v); break; }
        case 5125: { uint32_t v; std::memcpy(&v, p, 4); out.push_back(v); break; }
        default: { float v; std::memcpy(&v, p, 4); out.push_back(v); break; }
      }
    }
  return out;
}

}  // namespace mnk::gltf
