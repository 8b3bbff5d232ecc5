// Handles of the synthesis C API (internal).
#pragma once

#include <memory>

#include "model/shape_model.h"
#include "synth/synthesizer.h"

struct mnk_synth {
  explicit mnk_synth(std::shared_ptr<const mnk::model::ShapeModel> m) : model(m), synth(std::move(m)) {}
  std::shared_ptr<const mnk::model::ShapeModel> model;  // handed on to each body
  mnk::synth::Synthesizer synth;
};

struct mnk_body {
  std::shared_ptr<const mnk::model::ShapeModel> model;  // faces, item units, landmark ids
  mnk::synth::Result result;
  mnk::MatrixX3d landmarks;  // #landmarks by 3, on result.V
};
