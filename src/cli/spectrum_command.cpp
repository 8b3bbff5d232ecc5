// manikin spectrum FILE [--group NAME] [--kind mds|lb] [--k N] [--raw]: a shape spectrum, one
// value per line.
#include <cstdio>
#include <string>
#include <vector>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

int spectrum_command(const Args& args) {
  std::string path, group;
  mnk_spectrum_options o = MNK_SPECTRUM_OPTIONS_INIT;
  CLI::App app = command_app("spectrum",
                             "Prints the MDS (default) or Laplace-Beltrami descriptor lambda_3..lambda_{k+2} / lambda_2,\n"
                             "or with --raw the eigenvalues lambda_1..lambda_{k+2}, one value per line.");
  app.add_option("file", path, "the mesh file")->required();
  app.add_option("--group", group, "only this OBJ face group");
  add_choice<int>(app, "--kind", o.kind, {{"mds", MNK_SPECTRUM_MDS}, {"lb", MNK_SPECTRUM_LAPLACE_BELTRAMI}},
                  "the spectrum (default mds)");
  add_count(app, "--k", o.k, "descriptor length (default " + std::to_string(o.k) + ")", 1, 1000000);
  app.add_flag_callback("--raw", [&] { o.raw = 1; }, "print the eigenvalues instead of the descriptor");
  if (const auto exit = parse_options(app, args)) return *exit;

  mnk_read_options ro = MNK_READ_OPTIONS_INIT;
  if (!group.empty()) ro.group = group.c_str();
  mnk_mesh* mesh = nullptr;
  if (mnk_mesh_read(&mesh, path.c_str(), &ro) != MNK_OK) return report_failure("cannot read " + path);
  std::vector<double> values(o.k + (o.raw ? 2u : 0u));
  size_t needed = 0;
  const int rc = mnk_mesh_spectrum(mesh, &o, values.data(), values.size(), &needed);
  mnk_mesh_free(mesh);
  if (rc != MNK_OK) return report_failure("cannot compute the spectrum of " + path);
  for (double v : values) std::printf("%.17g\n", v);
  return kOk;
}

}  // namespace cli
