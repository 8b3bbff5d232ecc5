// The protocol table (every ANSUR II column as a tape item): its kinds on shapes with known
// answers, the table against ANSUR II's column list, every item on the template, left/right
// agreement, the status of an item a body cannot provide, the text form, and the C API.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "body/joint_points.h"
#include "body/protocol_tape.h"
#include "body/template.h"
#include "io/ansur_table.h"
#include "manikin/manikin.h"
#include "measure/definition_text.h"
#include "measure/shapes.h"
#include "measure/tape.h"
#include "pose/pose.h"
#include "measure/sided_landmarks.h"
#include "support/test_data.h"

namespace {

using namespace mnk::measure;
using mnk::test::landmark_near;

// A virtual point at the vertex of m nearest p.
Landmark virtual_near(const mnk::TriMesh& m, const std::string& id, const Eigen::Vector3d& p) {
  Eigen::Index v;
  (m.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&v);
  Landmark l;
  l.id = id;
  l.weights = {{static_cast<int32_t>(v), 1.0}};
  return l;
}

ItemResult measure_one(const mnk::TriMesh& m, std::vector<Landmark> L, ItemDef item) {
  const Tape tape(m.F, m.V.rows(), LandmarkSet(std::move(L)), {std::move(item)});
  return tape.measure(m.V).results[0];
}

Segment seg(int sign, const std::string& a, const std::string& b, int axis = -1) {
  Segment s;
  s.sign = sign;
  s.a = PointRef{{a}};
  s.b = PointRef{{b}};
  s.axis = axis;
  return s;
}

ItemDef item_of(Kind k) {
  ItemDef it;
  it.id = "item";
  it.unit = "mm";
  it.def.kind = k;
  return it;
}

mnk::TriMesh cylinder() { return mnk::test::elliptic_cylinder(100, 100, 64, 10, 300, true); }

std::vector<Landmark> corners(const mnk::TriMesh& m) {
  return {virtual_near(m, "a", {100, 0, 0}), virtual_near(m, "b", {-100, 0, 0}),
          virtual_near(m, "c", {-100, 300, 0}), virtual_near(m, "mid", {-100, 120, 0})};  // unstaggered rows
}

TEST(ProtocolKinds, ChainAddsAndSubtractsSegments) {
  const auto m = cylinder();
  ItemDef it = item_of(Kind::Chain);
  it.def.segments = {seg(1, "a", "b"), seg(1, "b", "c", 1)};
  auto r = measure_one(m, corners(m), it);
  ASSERT_EQ(r.status, ItemStatus::Ok) << r.message;
  EXPECT_NEAR(r.value, 200 + 300, 1e-9);
  it.def.segments = {seg(1, "b", "c"), seg(-1, "a", "b", 0)};
  r = measure_one(m, corners(m), it);
  EXPECT_NEAR(r.value, 300 - 200, 1e-9);
}

TEST(ProtocolKinds, AnItemThatComesOutNegativeIsRefusedWithItsReason) {
  const auto m = cylinder();
  ItemDef it = item_of(Kind::Chain);
  it.def.segments = {seg(1, "a", "b"), seg(-1, "b", "c", 1)};  // 200 - 300
  const auto r = measure_one(m, corners(m), it);
  EXPECT_EQ(r.status, ItemStatus::DegenerateLandmark);
  EXPECT_TRUE(std::isnan(r.value));
  EXPECT_NE(r.message.find("negative"), std::string::npos) << r.message;
}

TEST(ProtocolKinds, HeightPlusSegments) {
  const auto m = cylinder();
  ItemDef it = item_of(Kind::Height);
  it.def.points = {PointRef{{"c"}}};
  it.def.segments = {seg(-1, "b", "mid")};
  const auto r = measure_one(m, corners(m), it);
  ASSERT_EQ(r.status, ItemStatus::Ok) << r.message;
  EXPECT_NEAR(r.value, 300 - 120, 1e-9);
}

TEST(ProtocolKinds, SeatedHeightIsHeightAboveTheHipPlusTheSeatDepth) {
  const auto m = cylinder();
  auto L = corners(m);
  L.push_back(virtual_near(m, "hip", {0, 300, 0}));  // the top cap's centre: x = z = 0, y = 300
  ItemDef it = item_of(Kind::SeatedHeight);
  it.def.points = {PointRef{{"c"}}, PointRef{{"mid"}}};
  // The seat region: the bottom rows; its least z is -100 (the cylinder's back).
  it.def.region.hi[1] = Bound{PointRef{{"a"}}, 40};
  // hip = "mid" (x -100, y 120, z 0): c.y - hip.y + (hip.z - (-100)) = 180 + 100.
  const auto r = measure_one(m, L, it);
  ASSERT_EQ(r.status, ItemStatus::Ok) << r.message;
  EXPECT_NEAR(r.value, 180 + 100, 1e-9);
}

TEST(ProtocolKinds, GirthNormalToATiltedLimbIsItsCircumference) {
  auto m = mnk::test::elliptic_cylinder(40, 40, 96, 40, 400, true, 0.2);
  const double a = 35 * M_PI / 180;  // tilt the limb 35 degrees about z
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  m.V = (m.V * R.transpose()).eval();
  const Eigen::Vector3d axis = R * Eigen::Vector3d::UnitY();
  ItemDef it = item_of(Kind::Girth);
  it.def.plane = PlaneKind::NormalAlong;
  it.def.points = {PointRef{{"m"}}, PointRef{{"lo"}}, PointRef{{"hi"}}};
  std::vector<Landmark> L = {virtual_near(m, "lo", 0 * axis), virtual_near(m, "hi", 400 * axis),
                             virtual_near(m, "m", 200 * axis)};
  // The cap centres are the exact ends of the axis; "m" is the top cap's centre shifted half way.
  L[2].weights = {{static_cast<int32_t>(m.V.rows() - 2), 0.5}, {static_cast<int32_t>(m.V.rows() - 1), 0.5}};
  auto r = measure_one(m, L, it);
  ASSERT_EQ(r.status, ItemStatus::Ok) << r.message;
  EXPECT_NEAR(r.value, 2 * M_PI * 40, 0.3);
  // Horizontal, the same limb cuts an ellipse 1/cos(35 deg) long: the normal plane matters.
  ItemDef h = item_of(Kind::Girth);
  h.def.points = {PointRef{{"m"}}};
  const auto rh = measure_one(m, L, h);
  ASSERT_EQ(rh.status, ItemStatus::Ok) << rh.message;
  EXPECT_GT(rh.value, 2 * M_PI * 40 + 20);
  // A search along the axis stays on the limb and finds the same circumference.
  it.def.search = Search::Max;
  it.def.range_lo = Bound{PointRef{{"lo"}}, 50};
  it.def.range_hi = Bound{PointRef{{"hi"}}, -50};
  r = measure_one(m, L, it);
  ASSERT_EQ(r.status, ItemStatus::Ok) << r.message;
  EXPECT_NEAR(r.value, 2 * M_PI * 40, 0.3);
}

TEST(ProtocolKinds, HullOfAllLoopsSpansTwoLimbs) {
  // Two cylinders r = 50 with axes 300 mm apart: the hull of both sections is 2 pi r + 2 d.
  const auto one = mnk::test::elliptic_cylinder(50, 50, 96, 10, 300, true);
  mnk::TriMesh m;
  m.V.resize(2 * one.V.rows(), 3);
  m.F.resize(2 * one.F.rows(), 3);
  m.V << one.V, one.V.rowwise() + Eigen::RowVector3d(300, 0, 0);
  m.F << one.F, one.F.array() + static_cast<int>(one.V.rows());
  ItemDef it = item_of(Kind::Girth);
  it.def.points = {PointRef{{"a"}}};
  it.def.hull_all = true;
  const auto r = measure_one(m, {landmark_near(m, "a", {50, 150, 0})}, it);
  ASSERT_EQ(r.status, ItemStatus::Ok) << r.message;
  EXPECT_NEAR(r.value, 2 * M_PI * 50 + 600, 0.5);
}

TEST(ProtocolKinds, BreadthFromAPoint) {
  const auto m = cylinder();
  ItemDef it = item_of(Kind::Breadth);
  it.def.axis = Axis::X;
  it.def.points = {PointRef{{"b"}}};
  it.def.extent_side = 1;
  const auto r = measure_one(m, corners(m), it);
  ASSERT_EQ(r.status, ItemStatus::Ok) << r.message;
  EXPECT_NEAR(r.value, 200, 1e-9);  // b is at x = -100, the largest x is +100
}

// --- the table ---------------------------------------------------------------------------

std::vector<std::string> ansur_columns() {
  std::ifstream f(mnk::test::shared_dir() + "/data/ansur2/COLUMNS.txt");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    int index = 0;
    std::string name;
    s >> index >> name;
    if (index >= 1 && index <= 93) out.push_back(name);
  }
  return out;
}

TEST(ProtocolTable, EveryAnsurColumnInOrderThenTheTapeOnlyItems) {
  const auto cols = ansur_columns();
  ASSERT_EQ(cols.size(), 93u);
  const auto& items = protocol_items();
  ASSERT_EQ(items.size(), 97u);
  std::set<std::string> ids;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto& it = items[k];
    EXPECT_TRUE(ids.insert(it.id).second) << it.id;
    for (const auto& a : it.aliases) EXPECT_TRUE(ids.insert(a).second) << a;
    EXPECT_FALSE(it.posture.empty()) << it.id;
    EXPECT_FALSE(it.instrument.empty()) << it.id;
    EXPECT_FALSE(it.how.empty()) << it.id;
    if (k < 93) {
      EXPECT_EQ(it.id, cols[k]);
      EXPECT_EQ(it.ansur_column, cols[k]);
      EXPECT_FALSE(it.grade.empty()) << it.id;
      if (it.id != "weightkg") {
        EXPECT_GT(iso_limit_mm(it.iso_class), 0) << it.id;
      }
    } else {
      EXPECT_TRUE(it.ansur_column.empty()) << it.id;
    }
  }
  for (const char* thesis :
       {"hip_circumference", "stature", "weight", "arm_length_shoulder_wrist", "thumb_tip_reach", "face_length"})
    EXPECT_TRUE(ids.count(thesis)) << thesis;
  for (const char* only : {"armscye_circumference", "chest_girth_at_scye", "spine_to_shoulder", "spine_to_elbow"})
    EXPECT_EQ(items[static_cast<std::size_t>(std::find_if(items.begin(), items.end(),
                                                          [&](const ItemDef& i) { return i.id == only; }) -
                                             items.begin())]
                  .id,
              only);
}

struct Template : testing::Test {
  static const mnk::body::Template& t() {
    static const mnk::body::Template tt = mnk::body::load_template(mnk::test::shared_dir());
    return tt;
  }
  static const mnk::skeleton::BodyRig& rig() {
    static const auto r = mnk::skeleton::load_body_rig(mnk::test::shared_dir());
    return r;
  }
  static const Tape& tape() {
    static const Tape tp = mnk::body::protocol_tape(t(), rig());
    return tp;
  }
};

TEST_F(Template, EveryItemIsTakenAndInsideTheSurveysRange) {
  const auto table = mnk::io::read_ansur(mnk::test::shared_dir() + "/data/ansur2");
  const auto r = tape().measure(t().mesh.V);
  const auto& items = tape().items();
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto& it = items[k];
    ASSERT_EQ(r.results[k].status, ItemStatus::Ok) << it.id << ": " << r.results[k].message;
    if (it.ansur_column.empty()) continue;
    // The template (a 1.67 m MakeHuman default body) must lie within the range of ANSUR II's
    // 6,068 people, widened by 15%: a definition that measures something else falls outside.
    const std::size_t c = table.column(it.ansur_column);
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : table.subjects) lo = std::min(lo, s.values[c]), hi = std::max(hi, s.values[c]);
    lo *= it.ansur_scale;
    hi *= it.ansur_scale;
    EXPECT_GE(r.results[k].value, lo * 0.85) << it.id;
    EXPECT_LE(r.results[k].value, hi * 1.15) << it.id;
  }
}

TEST_F(Template, ThesisIdsAreAliasesOfTheSameMeasurement) {
  EXPECT_EQ(tape().find_item("hip_circumference"), tape().find_item("buttockcircumference"));
  EXPECT_EQ(tape().find_item("weight"), tape().find_item("weightkg"));
  EXPECT_EQ(tape().find_item("face_length"), tape().find_item("mentonsellionlength"));
  EXPECT_GE(tape().find_item("spine_to_elbow"), 93);
  EXPECT_EQ(tape().find_item("no_such_item"), -1);
  // An alias whose definition the protocol keeps is the thesis item's value exactly, the thesis
  // item taken on the body posed as the protocol item is (standing, arms hanging).
  const Tape thesis(t().mesh.F, t().mesh.V.rows(), t().landmarks);
  const auto standing = mnk::body::protocol_poser(rig())->pose(t().mesh.V, {"standing"}, false);
  const auto a = tape().measure(t().mesh.V, {tape().find_item("chest_circumference")});
  const auto b = thesis.measure(standing[0].V, {thesis.find_item("chest_circumference")});
  EXPECT_EQ(a.results[0].value, b.results[0].value);
}

using mnk::test::mirror;

void mirror_x(Region& r, bool& changed) {
  for (int a = 0; a < 3; ++a) changed |= mirror(r.lo[a].point) | mirror(r.hi[a].point);
  // x >= P.x + o mirrors to x <= P'.x - o: the bounds swap ends and their offsets change sign.
  std::swap(r.lo[0], r.hi[0]);
  r.lo[0].offset = -r.lo[0].offset;
  r.hi[0].offset = -r.hi[0].offset;
}

TEST_F(Template, LeftAndRightAgree) {
  std::vector<ItemDef> items;
  for (const auto& it : protocol_items()) {
    ItemDef m = it;
    bool changed = false;
    Definition& d = m.def;
    for (auto& p : d.points) changed |= mirror(p);
    mirror_x(d.region, changed);
    mirror_x(d.loop_region, changed);
    changed |= mirror(d.range_lo.point) | mirror(d.range_hi.point);
    for (auto& s : d.segments) changed |= mirror(s.a) | mirror(s.b);
    for (auto& [a, b] : d.excluded_segments) changed |= mirror(a) | mirror(b);
    for (auto& part : d.parts) part = mnk::test::swap_side(part);
    d.clip_side = -d.clip_side;
    if (d.kind == Kind::Breadth && d.axis == Axis::X) d.extent_side = -d.extent_side;
    changed |= !d.parts.empty() && d.parts != it.def.parts;
    if (!changed) continue;
    items.push_back(it);
    items.push_back(m);
  }
  ASSERT_GE(items.size(), 120u);
  const Tape tp(t().mesh.F, t().mesh.V.rows(), mnk::body::protocol_landmarks(t()), items, {},
                mnk::body::part_labels(rig().parts), mnk::body::protocol_poser(rig()));
  const auto r = tp.measure(t().mesh.V);
  for (std::size_t k = 0; k < items.size(); k += 2) {
    ASSERT_EQ(r.results[k].status, ItemStatus::Ok) << items[k].id;
    ASSERT_EQ(r.results[k + 1].status, ItemStatus::Ok) << items[k].id << " (right): " << r.results[k + 1].message;
    // The mesh is mirror-symmetric to 0.01 mm, its triangulation not quite: within 0.5 mm (ISO's
    // tightest limit is 1 mm).
    EXPECT_NEAR(r.results[k].value, r.results[k + 1].value, 0.5) << items[k].id;
  }
}

TEST_F(Template, AnItemTheBodyCannotProvideSaysWhyAndTheOthersStand) {
  // Flatten the left hand (the rig's hand_l part) onto a line through its wrist joint: its
  // faces have no area, so the items on its landmarks cannot be taken; the items elsewhere
  // stand (its bones keep a length along the line, so the body can still be posed).
  mnk::MatrixX3d V = t().mesh.V;
  const auto L = tape().landmark_positions(V);
  const Eigen::RowVector3d wrist = L.row(tape().landmarks().index("joint_l_hand"));
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (rig().parts.vertex_part[static_cast<std::size_t>(v)] == mnk::skeleton::BodyPart::HandL)
      V(v, 1) = wrist.y(), V(v, 2) = wrist.z();
  const auto r = tape().measure(V);
  for (const char* id : {"handlength", "handbreadth", "handcircumference"}) {
    const int k = tape().find_item(id);
    EXPECT_NE(r.results[static_cast<std::size_t>(k)].status, ItemStatus::Ok) << id;
    EXPECT_TRUE(std::isnan(r.results[static_cast<std::size_t>(k)].value)) << id;
    EXPECT_FALSE(r.results[static_cast<std::size_t>(k)].message.empty()) << id;
  }
  for (const char* id : {"stature", "waistcircumference", "footlength", "headcircumference", "sittingheight"})
    EXPECT_EQ(r.results[static_cast<std::size_t>(tape().find_item(id))].status, ItemStatus::Ok) << id;
}

// Each item is taken on the body posed into its protocol posture: the values equal what the
// poser's own meshes give (pose::Poser, independently of the tape), and differ from the
// template's A-pose where the posture matters.
TEST_F(Template, ItemsAreTakenOnTheBodyPosedIntoTheirPosture) {
  const mnk::pose::Poser poser(rig(), mnk::pose::Poser(mnk::test::shared_dir()).regressor());
  const auto& V = t().mesh.V;
  const auto value = [&](const char* id) {
    const auto r = tape().measure(V, {tape().find_item(id)}).results[0];
    EXPECT_EQ(r.status, ItemStatus::Ok) << id << ": " << r.message;
    return r.value;
  };
  EXPECT_EQ(tape().item_mesh_postures()[static_cast<std::size_t>(tape().find_item("sittingheight"))], "seated");
  EXPECT_EQ(tape().item_mesh_postures()[static_cast<std::size_t>(tape().find_item("span"))], "span");
  EXPECT_EQ(tape().item_mesh_postures()[static_cast<std::size_t>(tape().find_item("weightkg"))], "");
  const int head = tape().landmarks().index("top_of_head");
  const int wrist = tape().landmarks().index("wrist_radial_l");
  // Sitting height: the top of the head above the seated body's seat plane, which the ANSUR
  // hard seat raises above the posed flesh's lowest point.
  const auto seated = poser.pose(V, "seated");
  const double head_y = landmark_position(tape().landmarks()[static_cast<std::size_t>(head)], seated.V).y();
  EXPECT_NEAR(value("sittingheight"), head_y - (seated.seat_height + mnk::body::kAnsurSeatCompression), 1e-9);
  EXPECT_LT(value("sittingheight"), 0.6 * value("stature"));
  // Wrist height: the stylion of the hanging arm above the floor, lower than on the A-pose.
  const auto standing = poser.pose(V, "standing");
  const double wrist_y = landmark_position(tape().landmarks()[static_cast<std::size_t>(wrist)], standing.V).y();
  EXPECT_NEAR(value("wristheight"), wrist_y - standing.V.col(1).minCoeff(), 1e-9);
  EXPECT_LT(value("wristheight"), landmark_position(tape().landmarks()[static_cast<std::size_t>(wrist)], V).y() - 20);
  // Span: fingertip to fingertip of the arms spread, the width of the span-posed body.
  const auto span = poser.pose(V, "span");
  EXPECT_NEAR(value("span"), span.V.col(0).maxCoeff() - span.V.col(0).minCoeff(), 1e-9);
  EXPECT_GT(value("span"), V.col(0).maxCoeff() - V.col(0).minCoeff() + 100);
}

TEST_F(Template, AnItemWhosePostureCannotBePosedSaysWhy) {
  // A tape without a poser takes the items of posture "" and refuses the others, naming why.
  const Tape no_poser(t().mesh.F, t().mesh.V.rows(), mnk::body::protocol_landmarks(t()), protocol_items(), {},
                      mnk::body::part_labels(rig().parts));
  const auto r = no_poser.measure(t().mesh.V, {no_poser.find_item("sittingheight"), no_poser.find_item("weightkg")});
  EXPECT_EQ(r.results[0].status, ItemStatus::PoseFailed);
  EXPECT_TRUE(std::isnan(r.results[0].value));
  EXPECT_NE(r.results[0].message.find("no poser"), std::string::npos) << r.results[0].message;
  EXPECT_EQ(r.results[1].status, ItemStatus::Ok);
  // A body collapsed onto one point has bones of zero length: it cannot be posed, and the posed
  // items say so (with the posture and the bone), never a number.
  mnk::MatrixX3d V = t().mesh.V;
  V.rowwise() = V.row(0);
  const auto c = tape().measure(V);
  const int sit = tape().find_item("sittingheight");
  EXPECT_EQ(c.results[static_cast<std::size_t>(sit)].status, ItemStatus::PoseFailed);
  EXPECT_NE(c.results[static_cast<std::size_t>(sit)].message.find("seated"), std::string::npos)
      << c.results[static_cast<std::size_t>(sit)].message;
  EXPECT_NE(c.results[static_cast<std::size_t>(sit)].message.find("zero length"), std::string::npos)
      << c.results[static_cast<std::size_t>(sit)].message;
  EXPECT_STREQ(item_status_name(ItemStatus::PoseFailed), "posture not posed");
}

TEST_F(Template, TextFormReadsBackToTheSameMeasurements) {
  const std::string text = format_items(protocol_items());
  const auto parsed = parse_items(text, "protocol");
  EXPECT_EQ(format_items(parsed), text);
  const Tape again(t().mesh.F, t().mesh.V.rows(), mnk::body::protocol_landmarks(t()), parsed, {},
                   mnk::body::part_labels(rig().parts), mnk::body::protocol_poser(rig()));
  const auto a = tape().measure(t().mesh.V), b = again.measure(t().mesh.V);
  for (std::size_t k = 0; k < a.results.size(); ++k) EXPECT_EQ(a.results[k].value, b.results[k].value) << k;
  // The thesis items' text has none of the new keys: a model file written before reads the same.
  const std::string thesis = format_items(standard_items());
  for (const char* key : {"\nposture=", "\nsegments=", "\naliases=", "\nhull_all=", "\ngrade="})
    EXPECT_EQ(thesis.find(key), std::string::npos) << key;
}

TEST(ProtocolCapi, TheTableThroughTheCApi) {
  mnk_template* tmpl = nullptr;
  mnk_tape* tape = nullptr;
  mnk_mesh* body = nullptr;
  ASSERT_EQ(mnk_template_load(&tmpl, mnk::test::shared_dir().c_str()), MNK_OK) << mnk_error_last()->message;
  mnk_tape_options o = MNK_TAPE_OPTIONS_INIT;
  o.table = MNK_TAPE_TABLE_PROTOCOL;
  ASSERT_EQ(mnk_tape_new(&tape, tmpl, &o), MNK_OK) << mnk_error_last()->message;
  ASSERT_EQ(mnk_template_mesh(&body, tmpl, MNK_UP_Y), MNK_OK);
  const size_t n = mnk_tape_item_count(tape);
  ASSERT_EQ(n, 97u);
  std::vector<mnk_item_value> v(n);
  ASSERT_EQ(mnk_tape_measure(tape, body, nullptr, n, v.data()), MNK_OK);
  for (size_t k = 0; k < n; ++k) {
    mnk_item_info info;
    ASSERT_EQ(mnk_tape_item_info(tape, k, &info), MNK_OK);
    mnk_item_protocol p = MNK_ITEM_PROTOCOL_INIT;
    ASSERT_EQ(mnk_tape_item_protocol(tape, k, &p), MNK_OK);
    EXPECT_GT(std::strlen(info.unit), 0u) << info.id;
    EXPECT_GT(std::strlen(p.posture), 0u) << info.id;
    EXPECT_GT(std::strlen(p.instrument), 0u) << info.id;
    if (std::strcmp(info.id, "weightkg") != 0) {
      EXPECT_GT(info.iso_limit_mm, 0) << info.id;
    }
    EXPECT_EQ(v[k].status, MNK_ITEM_OK) << info.id << ": " << v[k].message;
  }
  size_t hip = 0, buttock = 0;
  ASSERT_EQ(mnk_tape_find_item(tape, "hip_circumference", &hip), MNK_OK);
  ASSERT_EQ(mnk_tape_find_item(tape, "buttockcircumference", &buttock), MNK_OK);
  EXPECT_EQ(hip, buttock);
  mnk_item_protocol p = MNK_ITEM_PROTOCOL_INIT;
  ASSERT_EQ(mnk_tape_item_protocol(tape, hip, &p), MNK_OK);
  EXPECT_STREQ(p.aliases, "hip_circumference");
  size_t ipd = 0;
  ASSERT_EQ(mnk_tape_find_item(tape, "interpupillarybreadth", &ipd), MNK_OK);
  ASSERT_EQ(mnk_tape_item_protocol(tape, ipd, &p), MNK_OK);
  EXPECT_EQ(p.ansur_scale, 0.1);
  EXPECT_EQ(mnk_tape_item_protocol(tape, n, &p), MNK_ERANGE);
  p.version = 99;
  EXPECT_EQ(mnk_tape_item_protocol(tape, 0, &p), MNK_EVERSION);
  mnk_tape* bad = nullptr;
  o.table = 7;
  EXPECT_EQ(mnk_tape_new(&bad, tmpl, &o), MNK_EINVAL);
  EXPECT_NE(std::string(mnk_error_last()->message).find("table"), std::string::npos);
  // A version-1 options struct (no table field) still makes the thesis tape.
  mnk_tape_options v1 = MNK_TAPE_OPTIONS_INIT;
  v1.version = 1;
  v1.table = MNK_TAPE_TABLE_PROTOCOL;  // ignored: not part of a version-1 struct
  ASSERT_EQ(mnk_tape_new(&bad, tmpl, &v1), MNK_OK);
  EXPECT_EQ(mnk_tape_item_count(bad), 29u);
  mnk_tape_free(bad);
  mnk_mesh_free(body);
  mnk_tape_free(tape);
  mnk_template_free(tmpl);
}

}  // namespace
