// Scan fitting end to end on small, fast cases (the accuracy table comes from
// bench/scan_fit_eval, not from here): the template fitted to itself, to a rigidly moved copy
// in metres, to a proxy-mesh virtual scan of another body; and the explicit failures.
#include <gtest/gtest.h>

#include <numeric>

#include "body/template.h"
#include "manikin/scan.h"
#include "core/error.h"
#include "core/run_program.h"
#include "makehuman/proxy_binding.h"
#include "scan/scan_fitter.h"
#include "scan/virtual_scan.h"
#include "support/makehuman_bodies.h"
#include "support/test_data.h"

namespace mnk::scan {
namespace {

const body::Template& tmpl() {
  static const body::Template t = body::load_template(test::shared_dir());
  return t;
}

// The C API's defaults (MNK_SCAN_FITTER_OPTIONS_INIT, a macro the C header has to spell out)
// are the library's own.
TEST(ScanFitter, CApiDefaultsAreTheLibrarys) {
  mnk_scan_fitter_options c;
  ASSERT_EQ(mnk_scan_fitter_options_init(&c, MNK_SCAN_FITTER_OPTIONS_VERSION), MNK_OK);
  const ScanFitOptions cpp;
  EXPECT_EQ(c.shape_prior != 0, cpp.shape_prior);
  EXPECT_EQ(static_cast<int>(c.prior_components), cpp.prior_components);
  EXPECT_EQ(c.rough_registration != 0, cpp.rough);
  EXPECT_EQ(c.units, MNK_SCAN_UNITS_AUTO);
  EXPECT_FALSE(cpp.units.has_value());
  EXPECT_EQ(c.max_median_mm, cpp.max_median_mm);
  EXPECT_EQ(c.max_unsupported, cpp.max_unsupported);
  EXPECT_EQ(static_cast<int>(c.threads), cpp.threads);
}

ScanFitOptions no_prior() {
  ScanFitOptions o;
  o.shape_prior = false;
  return o;
}

double mean_error(const MatrixX3d& A, const MatrixX3d& B) { return (A - B).rowwise().norm().mean(); }

TEST(ScanFitter, TemplateFittedToItselfIsTheTemplate) {
  const ScanFitter f(tmpl(), nullptr, no_prior());
  const ScanFit fit = f.fit(tmpl().mesh);
  ASSERT_TRUE(fit.ok) << fit.failure;
  EXPECT_EQ(fit.units, Units::Millimetres);
  EXPECT_LT(mean_error(fit.in_scan, tmpl().mesh.V), 0.2);
  EXPECT_LT(mean_error(fit.body, tmpl().mesh.V), 0.2);
  EXPECT_LT(fit.unsupported_share, 0.01);
}

TEST(ScanFitter, RigidlyMovedCopyInMetres) {
  VirtualScanOptions o;
  o.proxy = nullptr;
  o.points = 0;
  Rigid m;
  m.R = (Eigen::AngleAxisd(0.35, Eigen::Vector3d(0.8, 0, 0.6)) * Eigen::AngleAxisd(2.3, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
  m.t = Eigen::Vector3d(400, 100, -250);
  TriMesh scan = tmpl().mesh;
  scan.V = m.apply(tmpl().mesh.V) * 0.001;
  const ScanFitter f(tmpl(), nullptr, no_prior());
  const ScanFit fit = f.fit(scan);
  ASSERT_TRUE(fit.ok) << fit.failure;
  EXPECT_EQ(fit.units, Units::Metres);
  EXPECT_TRUE(fit.units_detected);
  EXPECT_LT(mean_error(fit.in_scan, m.apply(tmpl().mesh.V)), 0.5);
  EXPECT_LT(mean_error(fit.body, tmpl().mesh.V), 0.5);
}

// A heavy, muscular male mix unlike the template, scanned as the closed 13,290-vertex proxy
// deformed with it and moved (~30% of its vertices are new positions).
VirtualScan far_body_proxy_scan() {
  test::MakehumanMacro macro;
  macro.gender = 1;
  macro.muscle = 0.8;
  macro.weight = 0.75;
  const MatrixX3d truth = body::to_body_frame(test::makehuman_body(macro), tmpl());
  const auto proxy = makehuman::load_proxy(test::shared_dir() + "/data/makehuman-proxies", "male_muscle_13290",
                                           static_cast<int32_t>(tmpl().mesh.V.rows()));
  VirtualScanOptions o;
  o.proxy = &proxy;
  o.seed = 7;
  return make_virtual_scan(truth, tmpl(), o);
}

TEST(ScanFitter, ProxyMeshVirtualScanOfAnotherBody) {
  // Truth: a MakeHuman body unlike the template (a heavy, muscular male mix); the scan is the
  // closed 13,290-vertex proxy deformed with it, moved; ~30% of its vertices are new positions.
  // Without the shape prior the fine registration alone cannot reach so far a body (it
  // rejects the far pairs: the failure test of the no-prior path).
  const VirtualScan v = far_body_proxy_scan();
  // A small shape space (16 simple macro mixes of tests/support, not containing the truth)
  // stands in for the MakeHuman one, which takes seconds to build.
  std::vector<MatrixX3d> bodies;
  for (const MatrixX3d& V : test::makehuman_bodies(16)) bodies.push_back(body::to_body_frame(V, tmpl()));
  ScanFitOptions opt;
  const ScanFitter f(tmpl(), std::make_shared<ShapeSpace>(shape_space_of(bodies, 8)), opt);
  const ScanFit fit = f.fit(v.scan);
  ASSERT_TRUE(fit.ok) << fit.failure;
  const double before = mean_error(v.motion.apply(tmpl().mesh.V), v.truth);
  const double after = mean_error(fit.in_scan, v.truth);
  EXPECT_GT(before, 10.0);  // the truth is far from the template
  EXPECT_LT(after, 4.0) << "before " << before;
  const ScanFit alone = ScanFitter(tmpl(), nullptr, no_prior()).fit(v.scan);
  EXPECT_FALSE(alone.ok);
  EXPECT_NE(alone.failure.find("no scan support"), std::string::npos) << alone.failure;
}

TEST(ScanFitter, RoughRegistrationNeedsTetgenAndSaysSo) {
  ScanFitOptions o = no_prior();
  o.rough = true;
  o.graph.tetgen = "/nonexistent/tetgen";
  try {
    const ScanFitter f(tmpl(), nullptr, o);
    FAIL() << "a fitter with the rough stage was made without tetgen";
  } catch (const NotFoundError& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install tetgen"), std::string::npos) << e.what();
  }
}

TEST(ScanFitter, RoughRegistrationBringsTheTemplateTowardsAnotherBody) {
  // The thesis' pipeline without a shape space: alignment, the embedded deformation graph,
  // the fine registration. On the proxy scan of a body far from the template the rough stage
  // must bring the template much closer than the fine stage alone (which is refused above).
  if (find_program("tetgen").empty()) GTEST_SKIP() << "tetgen is not installed (apt-get install tetgen)";
  const VirtualScan v = far_body_proxy_scan();
  ScanFitOptions o = no_prior();
  o.fine.stages.clear();  // the rough stage's own result
  const ScanFit alone = ScanFitter(tmpl(), nullptr, o).fit(v.scan);
  o.rough = true;
  o.graph.surface_vertices = 400;  // a smaller graph and schedule than the default, for time
  o.rough_fit.stages = {{1.0, 10.0, 10.0, 10.0, 200.0, 4}, {1.0, 10.0, 3.0, 3.0, 60.0, 4}};
  const ScanFitter f(tmpl(), nullptr, o);
  ASSERT_TRUE(f.graph());
  EXPECT_EQ(f.graph()->surface_source.size(), 400u);
  EXPECT_GT(f.graph()->nodes.rows(), 400);  // and TetGen's inner nodes
  const ScanFit rough = f.fit(v.scan);
  const double e_alone = mean_error(alone.in_scan, v.truth), e_rough = mean_error(rough.in_scan, v.truth);
  EXPECT_LT(e_rough, 0.7 * e_alone) << "alone " << e_alone << " rough " << e_rough;
  const auto mean = [](const std::vector<double>& d) { return std::accumulate(d.begin(), d.end(), 0.0) / d.size(); };
  EXPECT_LT(mean(rough.distance), 0.5 * mean(alone.distance));
  EXPECT_GT(rough.stage_seconds[2], 0);
}

TEST(ScanFitter, SomethingThatIsNotAStandingHumanFailsWithAReason) {
  // A 1 m cube's surface points: metres by its size, but no body.
  TriMesh cube;
  cube.V.resize(6 * 400, 3);
  int r = 0;
  for (int face = 0; face < 6; ++face)
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        Eigen::Vector3d p(i / 19.0, j / 19.0, face % 2);
        std::swap(p[2], p[face / 2]);
        cube.V.row(r++) = p.transpose();
      }
  const ScanFitter f(tmpl(), nullptr, no_prior());
  const ScanFit fit = f.fit(cube);
  EXPECT_FALSE(fit.ok);
  EXPECT_FALSE(fit.failure.empty());
}

TEST(ScanFitter, RefusesScansThatCannotBeBodies) {
  const ScanFitter f(tmpl(), nullptr, no_prior());
  TriMesh few;
  few.V = tmpl().mesh.V.topRows(40);
  EXPECT_THROW(f.fit(few), InvalidInputError);
  TriMesh cm = tmpl().mesh;
  cm.V *= 0.1;  // centimetres
  EXPECT_THROW(f.fit(cm), RangeError);
}

TEST(ScanFitter, ProgressCanCancel) {
  ScanFitOptions o = no_prior();
  int calls = 0;
  o.progress = [&](const char*, int, int) { return ++calls < 3; };
  const ScanFitter f(tmpl(), nullptr, o);
  EXPECT_THROW(f.fit(tmpl().mesh), CancelledError);
  EXPECT_EQ(calls, 3);
}

TEST(ScanFitter, LandmarksGiveTheAlignment) {
  Rigid m;
  m.R = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  m.t = Eigen::Vector3d(10, 20, 30);
  TriMesh scan = tmpl().mesh;
  scan.V = m.apply(tmpl().mesh.V);
  std::vector<ScanLandmark> lms;
  for (const char* id : {"top_of_head", "crotch", "acromion_l", "acromion_r", "heel_l"}) {
    const int i = tmpl().landmarks.index(id);
    lms.push_back({i, m.apply(measure::landmark_position(tmpl().landmarks[static_cast<std::size_t>(i)], tmpl().mesh.V))});
  }
  const ScanFitter f(tmpl(), nullptr, no_prior());
  const ScanFit fit = f.fit(scan, lms);
  ASSERT_TRUE(fit.ok) << fit.failure;
  EXPECT_LT(mean_error(fit.in_scan, scan.V), 0.5);
  lms.resize(2);
  EXPECT_THROW(f.fit(scan, lms), InvalidInputError);
}

}  // namespace
}  // namespace mnk::scan
