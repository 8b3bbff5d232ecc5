// The template and the rig's poser, loaded once per test program.
#pragma once

#include "body/template.h"
#include "pose/pose.h"
#include "support/test_data.h"

namespace mnk::pose::test_fixture {

struct Fixture {
  body::Template t = body::load_template_geometry(mnk::test::shared_dir());
  Poser poser{mnk::test::shared_dir()};
};

inline const Fixture& fx() {
  static const Fixture f;
  return f;
}

}  // namespace mnk::pose::test_fixture
