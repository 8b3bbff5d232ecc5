// manikin_landmark_tool [--write] [SHARED_DIR]: places the template's landmarks by the rules in
// src/body/landmark_rules.cpp and prints landmarks.csv (or, with --write, writes it into the
// source tree at MANIKIN_SOURCE_DIR/src/body/landmarks.csv); --positions lists id x y z in mm.
#include <cstdio>
#include <cstring>
#include <string>

#include "body/landmark_rules.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "support/test_data.h"

int main(int argc, char** argv) {
  bool write = false, positions = false;
  std::string shared = mnk::test::shared_dir();
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--write") == 0) write = true;
    else if (std::strcmp(argv[i], "--positions") == 0) positions = true;
    else shared = argv[i];
  }
  try {
    const auto g = mnk::body::load_template_geometry(shared);
    const auto set = mnk::body::place_landmarks(g);
    const std::string text = mnk::body::landmarks_csv_text(set);
    if (positions) {
      for (const auto& l : set.all()) {
        const Eigen::Vector3d p = mnk::measure::landmark_position(l, g.mesh.V);
        std::printf("%-18s %8.1f %8.1f %8.1f\n", l.id.c_str(), p.x(), p.y(), p.z());
      }
    } else if (write) {
      const std::string path = std::string(MANIKIN_SOURCE_DIR) + "/src/body/landmarks.csv";
      mnk::io::write_file_bytes(path, text);
      std::fprintf(stderr, "wrote %s\n", path.c_str());
    } else {
      std::fputs(text.c_str(), stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manikin_landmark_tool: %s\n", e.what());
    return 1;
  }
  return 0;
}
