// manikin spectrum FILE [--group NAME] [--kind mds|lb] [--k N] [--raw]: a shape spectrum, one
// value per line.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

int spectrum_command(const Args& args) {
  const std::string usage = "manikin spectrum FILE [--group NAME] [--kind mds|lb] [--k N] [--raw]";
  std::string path, group;
  mnk_spectrum_options o = MNK_SPECTRUM_OPTIONS_INIT;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help") {
      std::printf("usage: %s\nPrints the MDS (default) or Laplace-Beltrami descriptor lambda_3..lambda_{k+2} / lambda_2\n"
                  "(k = 500 by default), or with --raw the eigenvalues lambda_1..lambda_{k+2}.\n", usage.c_str());
      return kOk;
    } else if (args[i] == "--group") {
      if (++i == args.size()) return usage_error("spectrum", "--group needs a name", usage);
      group = args[i];
    } else if (args[i] == "--kind") {
      if (++i == args.size()) return usage_error("spectrum", "--kind needs mds or lb", usage);
      if (args[i] == "mds") o.kind = MNK_SPECTRUM_MDS;
      else if (args[i] == "lb") o.kind = MNK_SPECTRUM_LAPLACE_BELTRAMI;
      else return usage_error("spectrum", "--kind must be mds or lb, not '" + args[i] + "'", usage);
    } else if (args[i] == "--k") {
      if (++i == args.size()) return usage_error("spectrum", "--k needs a number", usage);
      char* end = nullptr;
      const long k = std::strtol(args[i].c_str(), &end, 10);
      if (!end || *end || k < 1 || k > 1000000) return usage_error("spectrum", "--k must be a positive integer", usage);
      o.k = static_cast<uint32_t>(k);
    } else if (args[i] == "--raw") {
      o.raw = 1;
    } else if (path.empty() && args[i].rfind("--", 0) != 0) {
      path = args[i];
    } else {
      return usage_error("spectrum", "unexpected argument '" + args[i] + "'", usage);
    }
  }
  if (path.empty()) return usage_error("spectrum", "no mesh file given", usage);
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
