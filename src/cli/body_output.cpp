#include "body_output.h"

#include <algorithm>
#include <cctype>

#include "cli_common.h"

namespace cli {

bool is_gltf_path(const std::string& path) {
  std::string p = path;
  std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto ends = [&](const std::string& e) { return p.size() >= e.size() && p.compare(p.size() - e.size(), e.size(), e) == 0; };
  return ends(".glb") || ends(".gltf");
}

BodyWriter::~BodyWriter() {
  mnk_template_free(tmpl_);
  mnk_poser_free(poser_);
}

const mnk_poser* BodyWriter::poser() {
  if (!poser_ && mnk_poser_new(&poser_, shared_dir_.c_str()) != MNK_OK)
    report_failure("cannot read the rig in " + shared_dir_);
  return poser_;
}

const mnk_template* BodyWriter::tmpl() {
  if (!tmpl_ && mnk_template_load(&tmpl_, shared_dir_.c_str()) != MNK_OK)
    report_failure("cannot read the template in " + shared_dir_);
  return tmpl_;
}

bool BodyWriter::prepare(const std::string& path) {
  return !is_gltf_path(path) || (poser() && tmpl());
}

int BodyWriter::write(const std::string& path, const mnk_mesh* mesh, const BodyExtras& extras) const {
  if (!is_gltf_path(path)) {
    if (!extras.posed) return mnk_mesh_write(mesh, path.c_str(), nullptr);
    mnk_mesh* posed = nullptr;
    int rc = mnk_posed_body_mesh(&posed, extras.posed);
    if (rc == MNK_OK) rc = mnk_mesh_write(posed, path.c_str(), nullptr);
    mnk_mesh_free(posed);
    return rc;
  }
  mnk_gltf_options o = MNK_GLTF_OPTIONS_INIT;
  o.name = extras.name.empty() ? nullptr : extras.name.c_str();
  o.poser = poser_;
  o.posed = extras.posed;
  o.tmpl = tmpl_;
  o.body = extras.body;
  o.extras_json = extras.extras_json.empty() ? nullptr : extras.extras_json.c_str();
  return mnk_gltf_write(extras.posed ? nullptr : mesh, path.c_str(), &o);
}

}  // namespace cli
