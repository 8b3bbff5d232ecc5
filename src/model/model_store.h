// A ShapeModel in a model file (docs/model-format.md lists the sections). Loading verifies
// every section's shape against the others, so a file that passes its checksums but does not
// describe a consistent model is refused with a message naming the section.
#pragma once

#include <memory>
#include <string>

#include "model/model_file.h"
#include "model/model_writer.h"
#include "model/shape_model.h"

namespace mnk::model {

// Adds every section of the model (and its provenance) to the writer.
void store_shape_model(const ShapeModel& model, ModelWriter& writer);

// CorruptError / FormatError naming the section when a section is missing, of the wrong type
// or shape, or inconsistent with the others.
std::shared_ptr<const ShapeModel> load_shape_model(const ModelFile& file);

}  // namespace mnk::model
