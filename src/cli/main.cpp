// manikin: command-line front end of the library.
#include <cstdio>
#include <cstring>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {
int info_command(const Args& args);
int convert_command(const Args& args);
int template_command(const Args& args);
int measure_command(const Args& args);
int render_command(const Args& args);
int model_info_command(const Args& args);
int population_command(const Args& args);
int eval_command(const Args& args);
int spectrum_command(const Args& args);
int build_command(const Args& args);
int generate_command(const Args& args);
int pose_command(const Args& args);
int tetra_command(const Args& args);
int sample_command(const Args& args);
int family_command(const Args& args);
int adjust_command(const Args& args);
int fit_scan_command(const Args& args);
}  // namespace cli

namespace {

struct Command {
  const char* name;
  int (*run)(const cli::Args&);
  const char* summary;
};

const Command kCommands[] = {
    {"info", cli::info_command, "counts, bounding box, genus, watertightness and problems of a mesh file"},
    {"convert", cli::convert_command, "convert a mesh between OBJ, PLY, STL and OFF"},
    {"template", cli::template_command, "write the template body (mm, floor at 0, Y or Z up)"},
    {"measure", cli::measure_command, "measure the 29 body-size items of a body (table or --json)"},
    {"render", cli::render_command, "render a body to PNG, front or side, optionally with landmarks"},
    {"model-info", cli::model_info_command, "verify a model file; list its format version, sections and provenance"},
    {"population", cli::population_command, "fit a body to every ANSUR II subject and write the population file"},
    {"eval", cli::eval_command, "accuracy of the baselines on the ANSUR II test split (CSV + Markdown)"},
    {"spectrum", cli::spectrum_command, "the MDS or Laplace-Beltrami shape spectrum of a mesh"},
    {"build", cli::build_command, "build a shape model from a population file"},
    {"fit-scan", cli::fit_scan_command, "fit the template to a body scan of any topology (mesh or points, mm or m)"},
    {"generate", cli::generate_command, "a body from body sizes (one, or a CSV batch), with requested vs achieved"},
    {"sample", cli::sample_command, "people drawn from the model's population, and their bodies (all cores)"},
    {"family", cli::family_command, "percentile or boundary manikins (summary CSV, contact-sheet PNG)"},
    {"pose", cli::pose_command, "pose a body: a named posture (seated, standing, span, ...) and/or joint angles"},
    {"tetra", cli::tetra_command, "a tetrahedral volume mesh (VTK, TetGen) of a closed surface, by tetgen"},
    {"adjust", cli::adjust_command, "deform a body so that the tape reads the values asked for (keeping the rest)"},
};

void print_help(std::FILE* to) {
  std::fprintf(to, "manikin %s: 3-D human body meshes from body measurements\n\nusage: manikin <command> [arguments]\n\ncommands:\n",
               mnk_version());
  for (const auto& c : kCommands) std::fprintf(to, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(to, "\n'manikin <command> --help' describes a command.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_help(stderr);
    return cli::kUsage;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_help(stdout);
    return cli::kOk;
  }
  if (name == "--version") {
    std::printf("manikin %s (%s)\n", mnk_version(), mnk_build_info());
    return cli::kOk;
  }
  for (const auto& c : kCommands)
    if (name == c.name) return c.run(cli::Args(argv + 2, argv + argc));
  std::fprintf(stderr, "manikin: unknown command '%s'\n\n", name.c_str());
  print_help(stderr);
  return cli::kUsage;
}
