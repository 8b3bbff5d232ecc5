// Writing a body to a file, for every command that writes one: the path's extension picks the
// format, a mesh format (.stl .ply .obj .off: mnk_mesh_write) or glTF 2.0 (.glb .gltf:
// mnk_gltf_write with the skeleton as joints, the skin, the template's landmarks and, for a
// synthesized body, its items in extras). The rig and the template are read from the shared
// data folder once, when a glTF file or a pose first needs them.
#pragma once

#include <string>

#include "manikin/manikin.h"

namespace cli {

// ".glb" or ".gltf" (any case).
bool is_gltf_path(const std::string& path);

// What goes with a body into a glTF file besides its mesh (all optional).
struct BodyExtras {
  const mnk_body* body = nullptr;          // a synthesized body: its gender and items
  const mnk_posed_body* posed = nullptr;   // the pose the mesh is in (its skeleton)
  std::string extras_json;                 // a JSON object added to the extras
  std::string name;                        // the body node's name ("" = "manikin")
};

class BodyWriter {
 public:
  explicit BodyWriter(std::string shared_dir) : shared_dir_(std::move(shared_dir)) {}
  ~BodyWriter();
  BodyWriter(const BodyWriter&) = delete;
  BodyWriter& operator=(const BodyWriter&) = delete;

  // Loads what writing `path` needs (for glTF: the rig and the template); false after printing
  // why. Call it before writing from several threads: write() itself only reads.
  bool prepare(const std::string& path);
  // The rig and the template (loaded on first use; NULL after printing why).
  const mnk_poser* poser();
  const mnk_template* tmpl();
  // The template if loaded, else NULL (for threads: no loading).
  const mnk_template* loaded_tmpl() const { return tmpl_; }

  // Writes the body to `path`: extras.posed's mesh when given (`mesh` is then its rest body and
  // unused), else `mesh`. An mnk status, the reason in mnk_error_last. A glTF path needs
  // prepare() first.
  int write(const std::string& path, const mnk_mesh* mesh, const BodyExtras& extras = {}) const;

 private:
  std::string shared_dir_;
  mnk_poser* poser_ = nullptr;
  mnk_template* tmpl_ = nullptr;
};

}  // namespace cli
