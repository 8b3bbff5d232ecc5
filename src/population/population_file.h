// The population file (.mnkp): one fitted body per ANSUR II subject, read by the model
// builder. Little-endian binary, version 1:
//
//   "MNKP" u32 version  u64 header_size  header  u32 crc32(header)
//   record*:  "RCD1"  u64 size  payload  u32 crc32(payload)
//   trailer:  "END1"  u64 record_count  u32 crc32(the records' crc32s in order)  u32 crc32(previous 16 bytes)
//
// Header: vertex count, the reference (neutral) body as float32 and its triangles, the names
// of the ANSUR II columns, fitted items and coefficients, and a free-text description of how
// the file was made. Records: see PopulationRecord; vertex positions are float32 coded
// losslessly against the reference body (float_codec.h).
//
// A file without its trailer is an unfinished build: PopulationWriter (resume) verifies every
// record, cuts a torn last record, and appends after the last good one. A new file appears
// with its whole header at once (temporary file + rename); each record and the trailer are
// flushed to the disk (fsync) before the next one, so a kill or a power loss at any point
// leaves a file that resumes, and a full disk leaves one that reads as unfinished.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "io/ansur_table.h"

namespace mnk::population {

inline constexpr uint32_t kPopulationVersion = 1;
inline constexpr std::string_view kProtocolAdjustedMark = "protocol-adjusted; ";

struct PopulationHeader {
  uint32_t version = kPopulationVersion;
  uint32_t vertex_count = 0;
  std::vector<float> reference;          // 3 * vertex_count, decimetres
  std::vector<int32_t> faces;            // 3 per triangle
  std::vector<std::string> ansur_columns;
  std::vector<std::string> items;        // fitted item ids, units as in population/ansur_items.h
  std::vector<std::string> coefficients; // names of the fitted coefficients
  std::string description;

  // True when two headers describe the same kind of file: all but the description, except
  // that both or neither must be protocol-adjusted.
  bool compatible_with(const PopulationHeader& other) const;
  // The description of a file whose fitted bodies were then adjusted onto their people's
  // protocol items (protocol_adjustment.h) begins with kProtocolAdjustedMark.
  bool protocol_adjusted() const;
};

struct PopulationRecord {
  int64_t subject_id = 0;
  io::Split split = io::Split::Train;
  bool male = false;
  double age_years = 0;
  int32_t dod_race = 0;
  std::vector<double> ansur;         // the subject's ANSUR II columns (file units)
  std::vector<double> targets;       // the subject's values of the fitted items
  std::vector<double> coefficients;  // fitted coefficients
  std::vector<double> measured;      // the fitted body's measured items
  double fit_cost = 0;
  int32_t evaluations = 0;
  std::vector<float> vertices;       // 3 * vertex_count, decimetres
};

class PopulationWriter {
 public:
  // Creates `path` (replacing it) or, with resume, continues it: the existing header must be
  // compatible (VersionError/InvalidInputError otherwise), every record is verified
  // (CorruptError on a bad record that is not the last), a torn last record and a trailer
  // are cut off.
  PopulationWriter(const std::string& path, const PopulationHeader& header, bool resume);
  ~PopulationWriter();
  PopulationWriter(const PopulationWriter&) = delete;
  PopulationWriter& operator=(const PopulationWriter&) = delete;

  bool contains(int64_t subject_id) const { return ids_.count(subject_id) != 0; }
  std::size_t record_count() const { return crcs_.size(); }

  // Appends and flushes one record. InvalidInputError when its sizes disagree with the header
  // or its subject is already in the file.
  void append(const PopulationRecord& r);
  // Writes the trailer and closes the file; later appends throw.
  void finish();

 private:
  // fwrite, fflush and fsync; IoError naming the path and the system's reason.
  void write_durably(std::string_view bytes, const char* what);

  std::string path_;
  PopulationHeader header_;
  std::FILE* file_ = nullptr;
  std::unordered_set<int64_t> ids_;
  std::vector<uint32_t> crcs_;
};

struct PopulationFile {
  PopulationHeader header;
  std::vector<PopulationRecord> records;
  bool complete = false;  // the trailer is present and matches
};

// Reads and verifies a whole file. CorruptError on a checksum mismatch or truncation
// (allow_unfinished accepts a file that merely lacks its trailer), VersionError on an
// unknown version, FormatError when it is not a population file.
PopulationFile read_population(const std::string& path, bool allow_unfinished = false);
// The same on a file's bytes; `path` names it in messages (and the fuzzer uses it).
PopulationFile parse_population(std::string_view bytes, const std::string& path, bool allow_unfinished = false);

}  // namespace mnk::population
