#include <gtest/gtest.h>

#include "body/template.h"
#include "core/error.h"
#include "scan/alignment.h"
#include "support/test_data.h"

namespace mnk::scan {
namespace {

Rigid some_motion(double heading_deg, double tilt_deg) {
  Rigid r;
  r.R = (Eigen::AngleAxisd(tilt_deg * M_PI / 180, Eigen::Vector3d(0.6, 0, 0.8)) *
         Eigen::AngleAxisd(heading_deg * M_PI / 180, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
  r.t = Eigen::Vector3d(120, -340, 55);
  return r;
}

TEST(FitRigid, RecoversAMotionAndAScale) {
  MatrixX3d A(5, 3);
  A << 0, 0, 0, 100, 0, 0, 0, 200, 0, 0, 0, 300, 50, 60, 70;
  const Rigid m = some_motion(70, 10);
  double s = 0;
  const Rigid r = fit_rigid(A, 1.1 * m.apply(A), &s);
  EXPECT_NEAR(s, 1.1, 1e-9);
  EXPECT_NEAR((r.R - m.R).norm(), 0, 1e-9);
  MatrixX3d line(3, 3);
  line << 0, 0, 0, 1, 1, 1, 2, 2, 2;
  EXPECT_THROW(fit_rigid(line, line), InvalidInputError);
}

TEST(AutoAlign, FindsTheTemplateTurnedAndTilted) {
  const body::Template t = body::load_template_geometry(test::shared_dir());
  for (double heading : {0.0, 95.0, 180.0, 290.0}) {
    SCOPED_TRACE(heading);
    const Rigid m = some_motion(heading, 25);
    double s = 0;
    const Rigid back = auto_align(m.apply(t.mesh.V), t.mesh.V, &s);
    const MatrixX3d V = back.apply(m.apply(t.mesh.V));
    // The height along the tilted principal axis is not exactly the Y extent; the initial
    // alignment only has to be close (the prior fit and the fine registration refine it).
    EXPECT_NEAR(s, 1.0, 1e-3);
    EXPECT_LT((V - t.mesh.V).rowwise().norm().mean(), 2.0);
    EXPECT_LT((V - t.mesh.V).rowwise().norm().maxCoeff(), 10.0);
  }
}

}  // namespace
}  // namespace mnk::scan
