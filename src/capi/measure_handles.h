// Handles of the measurement C API (internal).
#pragma once

#include <memory>

#include "body/template.h"
#include "measure/tape.h"

struct mnk_template {
  mnk::body::Template t;
};

struct mnk_tape {
  std::shared_ptr<const mnk::measure::Tape> tape;  // shared with the adjusters made from it
  std::vector<std::string> iso_names;  // per item, so that item_info can lend C strings
  std::vector<std::string> aliases;    // per item, space-joined, lent by item_protocol
};
