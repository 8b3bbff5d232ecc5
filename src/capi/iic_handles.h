// Definitions of the opaque IIC handles (internal). Coordinate sets and decoders hold the
// topology by shared_ptr, so the caller may free handles in any order.
#pragma once

#include <memory>

#include "iic/blend.h"
#include "iic/decode.h"
#include "iic/iic_topology.h"

struct mnk_iic_topology {
  std::shared_ptr<const mnk::iic::IicTopology> topo;
};

struct mnk_iic_coords {
  std::shared_ptr<const mnk::iic::IicTopology> topo;
  int storage = 0;                  // mnk_iic_storage
  mnk::iic::Coordinates d;          // used when storage == MNK_IIC_FLOAT64
  mnk::iic::CoordinatesF f;         // used when storage == MNK_IIC_FLOAT32
};

struct mnk_iic_decoder {
  explicit mnk_iic_decoder(std::shared_ptr<const mnk::iic::IicTopology> t) : dec(std::move(t)) {}
  mnk::iic::Decoder dec;
};
