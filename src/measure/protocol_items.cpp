// The protocol table: every measured column of ANSUR II as a tape item, id = column name, in
// the order of ../shared/data/ansur2/COLUMNS.txt, then the thesis' tape-only items. Each row
// names the posture ANSUR II takes the item in, the instrument, and the evidence grade of
// ../shared/docs/ansur-protocol.md ("-" where that document does not describe the item).
//
// Postures. The tape measures the body as given (standing; the template's A-pose). A posture
// whose mesh the tape does not pose is realised on the limb chain: a segment between joint
// centres keeps its length and hangs, reaches or folds (Definition::segments), and a seated
// height is the standing height above the hip joint centre plus the seat depth (the flesh
// behind the hip joint that rests on the seat when the thigh is horizontal, Kind::SeatedHeight).
// docs/measurements.md lists every row with its landmarks and path; docs/tape-validation.md
// shows how each definition compares with ANSUR II on fitted bodies.
//
// Items are taken on the body's left (+X, landmarks ending in _l); ANSUR II measures the right,
// the same on a symmetric body (tests/measure check left against right).
#include <map>

#include "core/error.h"
#include "measure/item_builders.h"
#include "measure/items.h"

namespace mnk::measure {

using namespace item_builders;

namespace {

Segment seg(int sign, std::string a, std::string b, int axis = -1) {
  Segment s;
  s.sign = sign;
  s.a = P(std::move(a));
  s.b = P(std::move(b));
  s.axis = axis;
  return s;
}

PointRef mean(std::vector<std::string> ids) {
  return PointRef{std::move(ids)};
}

Definition with(Definition d, std::vector<Segment> s) {
  for (auto& x : s) d.segments.push_back(std::move(x));
  return d;
}

Definition chain(std::vector<Segment> s) {
  Definition d;
  d.kind = Kind::Chain;
  d.segments = std::move(s);
  return d;
}

// Vertices of a box: per axis a lower and an upper bound (default: unbounded).
struct Box {
  Bound lo[3], hi[3];
};

Definition breadth(Axis axis, Box box) {
  Definition d;
  d.kind = Kind::Breadth;
  d.axis = axis;
  for (int a = 0; a < 3; ++a) d.region.lo[a] = box.lo[a], d.region.hi[a] = box.hi[a];
  return d;
}

// The seat of a seated body, on the standing body: the back of the left thigh just below the
// buttock (50 to 20 mm below the crotch), within 70 mm (x) of the hip joint centre.
Region seat_region() {
  Region r;
  r.lo[0] = B("joint_l_upper_leg", -70);
  r.hi[0] = B("joint_l_upper_leg", 70);
  r.lo[1] = B("crotch", -50);
  r.hi[1] = B("crotch", -20);
  return r;
}

Definition seated_height(std::string point, std::vector<Segment> s = {}) {
  Definition d;
  d.kind = Kind::SeatedHeight;
  d.points = {P(std::move(point)), P("joint_l_upper_leg")};
  d.region = seat_region();
  d.segments = std::move(s);
  return d;
}

// A girth perpendicular to the limb axis a -> b, through `anchor`, shifted `offset` mm along it.
Definition limb_girth(PointRef anchor, std::string a, std::string b, double offset = 0) {
  Definition d;
  d.kind = Kind::Girth;
  d.plane = PlaneKind::NormalAlong;
  d.points = {std::move(anchor), P(std::move(a)), P(std::move(b))};
  d.plane_offset = offset;
  return d;
}

// The same, the largest or smallest over the planes from lo to hi along the axis.
Definition searched_limb_girth(PointRef anchor, std::string a, std::string b, Search s, Bound lo, Bound hi) {
  Definition d = limb_girth(std::move(anchor), std::move(a), std::move(b));
  d.search = s;
  d.range_lo = std::move(lo);
  d.range_hi = std::move(hi);
  return d;
}

// An arm girth must not swallow the trunk: the spine (neck to pelvis joint) may not pass
// through its loop.
Definition without_trunk(Definition d) {
  d.excluded_segments.emplace_back(P("joint_neck"), P("joint_pelvis"));
  return d;
}

// The ear: lateral of tragion - 5 mm, within 35 mm of its height, from 45 mm behind it to 2 mm
// in front.
Box ear_box() {
  Box b;
  b.lo[0] = B("tragion_l", -5);
  b.lo[1] = B("tragion_l", -35);
  b.hi[1] = B("tragion_l", 35);
  b.lo[2] = B("tragion_l", -45);
  b.hi[2] = B("tragion_l", 2);
  return b;
}

// A horizontal band of the trunk at `level` (+-5 mm), between the x bounds given.
Box trunk_band(const std::string& level, Bound x_lo, Bound x_hi) {
  Box b;
  b.lo[1] = B(level, -5);
  b.hi[1] = B(level, 5);
  b.lo[0] = std::move(x_lo);
  b.hi[0] = std::move(x_hi);
  return b;
}

// Body-part sets of the girths and breadths (Definition::parts).
const std::vector<std::string> kTrunk = {"torso", "shoulder_l", "shoulder_r"};
const std::vector<std::string> kHips = {"torso", "thigh_l", "thigh_r"};

const std::map<std::string, const ItemDef*>& standard_by_id() {
  static const std::map<std::string, const ItemDef*> m = [] {
    std::map<std::string, const ItemDef*> out;
    for (const auto& it : standard_items()) out[it.id] = &it;
    return out;
  }();
  return m;
}

const ItemDef& standard(const std::string& id) {
  const auto it = standard_by_id().find(id);
  if (it == standard_by_id().end()) throw InternalError("protocol table names standard item '" + id + "'");
  return *it->second;
}

}  // namespace

const std::vector<ItemDef>& protocol_items() {
  static const std::vector<ItemDef> items = [] {
    std::vector<ItemDef> v;
    using I = IsoClass;
    // One ANSUR II column: id = column, with the posture, instrument and grade of the protocol.
    auto add = [&](std::string column, std::string name, I c, std::string posture, std::string instrument,
                   std::string grade, Definition d, std::string how) {
      ItemDef it;
      it.id = column;
      it.name = std::move(name);
      it.unit = "mm";
      it.ansur_column = std::move(column);
      it.iso_class = c;
      it.def = std::move(d);
      it.how = std::move(how);
      it.posture = std::move(posture);
      it.instrument = std::move(instrument);
      it.grade = std::move(grade);
      v.push_back(std::move(it));
    };
    // The same measurement as a thesis item: its definition (or `d` when given), its id as
    // the alias.
    auto alias = [&](std::string column, std::string thesis_id, std::string posture, std::string instrument,
                     std::string grade) {
      ItemDef it = standard(thesis_id);
      it.id = column;
      it.ansur_column = std::move(column);
      it.aliases = {std::move(thesis_id)};
      it.posture = std::move(posture);
      it.instrument = std::move(instrument);
      it.grade = std::move(grade);
      v.push_back(std::move(it));
    };
    const std::string standing = "standing", seated = "seated", elbow = "standing_elbow_flexed";
    const std::string anthro = "anthropometer", tape = "tape", caliper = "caliper";

    add("abdominalextensiondepthsitting", "abdominal extension depth, sitting", I::Depth, seated, caliper, "-",
        breadth(Axis::Z, [] {
          Box b;
          b.lo[1] = B("omphalion", -60);
          b.hi[1] = B("omphalion", 40);
          b.lo[0] = B("iliocristale_r");
          b.hi[0] = B("iliocristale_l");
          return b;
        }()),
        "largest front-to-back extent of the trunk from 60 mm below to 40 mm above omphalion (standing: the "
        "sitting fold of the abdomen is not modelled)");
    add("acromialheight", "acromial height", I::Height, standing, anthro, "P", height("acromion_l"),
        "floor to acromion");
    add("acromionradialelength", "acromion-radiale length", I::SegmentLength, standing, caliper, "-",
        distance("acromion_l", "radiale_l"), "straight distance acromion - radiale");
    alias("anklecircumference", "ankle_circumference", standing, tape, "P");
    add("axillaheight", "axilla height", I::Height, standing, anthro, "S", height("axilla_l"),
        "floor to the armpit apex");
    {
      Definition d;
      d.kind = Kind::Girth;
      d.plane = PlaneKind::ThroughTwoContainingAxis;
      d.axis = Axis::Y;
      d.points = {mean({"mtp_1_l", "mtp_5_l"}), P("mtp_1_l"), P("mtp_5_l")};
      add("balloffootcircumference", "ball of foot circumference", I::Foot, standing, tape, "-", d,
          "hull girth of the foot in the vertical plane through the first and fifth metatarsal heads");
    }
    add("balloffootlength", "ball of foot length", I::Foot, standing, caliper, "-",
        distance("heel_l", "mtp_1_l", Projection::Horizontal),
        "heel (pternion) to the first metatarsal head, projected on the floor");
    add("biacromialbreadth", "biacromial breadth", I::Breadth, standing, caliper, "-",
        distance("acromion_r", "acromion_l"), "straight distance between the acromions");
    add("bicepscircumferenceflexed", "biceps circumference, flexed", I::SmallGirth, "standing_biceps_flexed", tape,
        "-",
        without_trunk(searched_limb_girth(mean({"joint_l_shoulder", "joint_l_elbow"}), "joint_l_shoulder",
                                          "joint_l_elbow", Search::Max, B("joint_l_shoulder", 60),
                                          B("joint_l_elbow", -40))),
        "largest hull girth of the upper arm perpendicular to its axis, 60 mm below the shoulder joint to 40 mm "
        "above the elbow joint (relaxed: the flexed biceps is not modelled)");
    add("bicristalbreadth", "bicristal breadth", I::Breadth, standing, caliper, "-",
        distance("iliocristale_r", "iliocristale_l"), "straight distance between the iliac crests");
    alias("bideltoidbreadth", "shoulder_breadth", "seated", caliper, "P1");
    add("bimalleolarbreadth", "bimalleolar breadth", I::Foot, standing, caliper, "-",
        distance("malleolus_med_l", "malleolus_lat_l", Projection::Horizontal),
        "medial to lateral malleolus, projected on the floor");
    add("bitragionchinarc", "bitragion chin arc", I::Head, standing, tape, "-",
        path({"tragion_l", "supramenton", "tragion_r"}), "surface path tragion -> front of the chin -> tragion");
    add("bitragionsubmandibulararc", "bitragion submandibular arc", I::Head, standing, tape, "-",
        path({"tragion_l", "menton", "tragion_r"}), "surface path tragion -> under the chin (menton) -> tragion");
    alias("bizygomaticbreadth", "bizygomatic_breadth", standing, caliper, "P");
    {
      Definition d = without_arms(horizontal_girth("buttock_l"));
      add("buttockcircumference", "buttock circumference", I::LargeGirth, standing, tape, "P", d,
          "horizontal hull girth at the height of the rearmost point of the buttock");
      v.back().aliases = {"hip_circumference"};
    }
    add("buttockdepth", "buttock depth", I::Depth, standing, caliper, "-",
        breadth(Axis::Z, trunk_band("buttock_point", B("trochanterion_r"), B("trochanterion_l"))),
        "front-to-back extent of the trunk within 5 mm of the buttocks' rearmost point's height");
    add("buttockheight", "buttock height", I::Height, standing, anthro, "-", height("buttock_point"),
        "floor to the rearmost point of the buttocks");
    add("buttockkneelength", "buttock-knee length", I::SegmentLength, seated, anthro, "P1",
        chain({seg(1, "buttock_l", "joint_l_upper_leg", 2), seg(1, "joint_l_upper_leg", "joint_l_knee"),
               seg(1, "joint_l_knee", "knee_l", 2)}),
        "thigh horizontal: buttock behind the hip joint (z) + hip - knee joint + knee joint to the front of the "
        "patella (z)");
    add("buttockpopliteallength", "buttock-popliteal length", I::SegmentLength, seated, anthro, "S",
        chain({seg(1, "buttock_l", "joint_l_upper_leg", 2), seg(1, "joint_l_upper_leg", "joint_l_knee"),
               seg(-1, "knee_crease_l", "joint_l_knee", 2)}),
        "thigh horizontal: buttock behind the hip joint (z) + hip - knee joint - knee joint to the back of the "
        "knee (z)");
    add("calfcircumference", "calf circumference", I::SmallGirth, standing, tape, "-",
        left_half(searched_girth("joint_l_knee", Search::Max, B("joint_l_ankle", 100), B("joint_l_knee", -60))),
        "largest horizontal hull girth of the left lower leg from 100 mm above the ankle joint to 60 mm below the "
        "knee joint");
    add("cervicaleheight", "cervicale height", I::Height, standing, anthro, "P1", height("cervicale"),
        "floor to cervicale");
    add("chestbreadth", "chest breadth", I::Breadth, standing, caliper, "-",
        breadth(Axis::X, trunk_band("bust_point_l", B("axilla_r", -20), B("axilla_l", 20))),
        "left-right extent of the trunk within 5 mm of bust point height, up to 20 mm lateral of the armpits");
    alias("chestcircumference", "chest_circumference", standing, tape, "P");
    add("chestdepth", "chest depth", I::Depth, standing, caliper, "-",
        breadth(Axis::Z, trunk_band("bust_point_l", B("axilla_r", -20), B("axilla_l", 20))),
        "front-to-back extent of the trunk within 5 mm of bust point height");
    add("chestheight", "chest height", I::Height, standing, anthro, "P1", height("bust_point_l"),
        "floor to the chest (bust) point");
    alias("crotchheight", "crotch_height", standing, anthro, "P");
    add("crotchlengthomphalion", "crotch length (omphalion)", I::SegmentLength, standing, tape, "-",
        with(path({"omphalion", "crotch", "buttock_point"}), {seg(1, "buttock_point", "omphalion", 1)}),
        "surface path omphalion -> crotch -> buttock point, + buttock point up to omphalion height (y)");
    add("crotchlengthposterioromphalion", "crotch length, posterior (omphalion)", I::SegmentLength, standing, tape,
        "-", with(path({"crotch", "buttock_point"}), {seg(1, "buttock_point", "omphalion", 1)}),
        "surface path crotch -> buttock point, + buttock point up to omphalion height (y)");
    add("earbreadth", "ear breadth", I::Head, standing, caliper, "-", breadth(Axis::Z, ear_box()),
        "front-to-back extent of the ear (lateral of tragion - 5 mm, within 35 mm of its height)");
    add("earlength", "ear length", I::Head, standing, caliper, "-", breadth(Axis::Y, ear_box()),
        "vertical extent of the ear");
    {
      Definition d = breadth(Axis::X, ear_box());
      d.points = {P("tragion_l")};
      d.extent_side = 1;
      add("earprotrusion", "ear protrusion", I::Head, standing, caliper, "-", d,
          "the ear's outermost point lateral of tragion (x)");
    }
    add("elbowrestheight", "elbow rest height", I::Height, "seated_elbow_flexed", anthro, "S",
        seated_height("joint_l_shoulder",
                      {seg(-1, "joint_l_shoulder", "joint_l_elbow"), seg(-1, "joint_l_elbow", "olecranon_l")}),
        "seated, upper arm hanging: shoulder joint above the seat - upper arm (shoulder - elbow joint) - elbow "
        "joint to olecranon");
    add("eyeheightsitting", "eye height, sitting", I::Height, seated, anthro, "S", seated_height("joint_l_eye"),
        "seated: eye above the seat");
    add("footbreadthhorizontal", "foot breadth, horizontal", I::Foot, standing, caliper, "-",
        distance("mtp_1_l", "mtp_5_l", Projection::Horizontal), "first to fifth metatarsal head, on the floor");
    alias("footlength", "foot_length", standing, caliper, "P");
    add("forearmcenterofgriplength", "forearm-center of grip length", I::SegmentLength, elbow, caliper, "-",
        chain({seg(1, "olecranon_l", "joint_l_elbow"), seg(1, "joint_l_elbow", "joint_l_hand")}),
        "elbow at 90 degrees: olecranon to elbow joint + elbow to wrist joint (the grip axis, in the closed "
        "fist, lies at the wrist joint's level plus the palm's; see docs)");
    // The grip centre: the wrist joint to the middle finger's knuckle, halfway.
    {
      auto& d = v.back().def;
      Segment s;
      s.sign = 1;
      s.a = P("joint_l_hand");
      s.b = mean({"joint_l_hand", "joint_l_finger_3_1"});
      d.segments.push_back(s);
      v.back().how = "elbow at 90 degrees: olecranon to elbow joint + elbow to wrist joint + halfway to the middle "
                     "finger's knuckle (the grip axis)";
    }
    add("forearmcircumferenceflexed", "forearm circumference, flexed", I::SmallGirth, elbow, tape, "-",
        without_trunk(searched_limb_girth(mean({"joint_l_elbow", "joint_l_hand"}), "joint_l_elbow", "joint_l_hand",
                                          Search::Max, B("joint_l_elbow", 20), B("joint_l_hand", -120))),
        "largest hull girth of the forearm perpendicular to its axis, 20 mm below the elbow joint to 120 mm above "
        "the wrist joint");
    add("forearmforearmbreadth", "forearm-forearm breadth", I::Breadth, "seated_elbow_flexed", caliper, "S",
        chain({seg(1, "joint_r_shoulder", "joint_l_shoulder", 0), seg(1, "joint_l_elbow", "radiale_l"),
               seg(1, "joint_r_elbow", "radiale_r")}),
        "upper arms hanging, forearms forward: shoulder joint breadth (x) + elbow joint to radiale, both sides");
    add("forearmhandlength", "forearm-hand length", I::SegmentLength, elbow, caliper, "-",
        chain({seg(1, "olecranon_l", "joint_l_elbow"), seg(1, "joint_l_elbow", "joint_l_hand"),
               seg(1, "joint_l_hand", "dactylion_l")}),
        "elbow at 90 degrees, hand straight: olecranon to elbow joint + elbow to wrist joint + wrist joint to "
        "dactylion");
    add("functionalleglength", "functional leg length", I::SegmentLength, "seated_leg_extended", anthro, "S",
        chain({seg(1, "buttock_l", "joint_l_upper_leg", 2), seg(1, "joint_l_upper_leg", "joint_l_knee"),
               seg(1, "joint_l_knee", "joint_l_ankle"), seg(1, "heel_l", "joint_l_ankle", 1)}),
        "leg straight forward: buttock behind the hip joint (z) + hip - knee - ankle joints + ankle joint above "
        "the heel (y)");
    add("handbreadth", "hand breadth", I::Hand, "hand_flat", caliper, "P",
        distance("metacarpal_2_l", "metacarpal_5_l"), "straight distance metacarpale II - metacarpale V");
    {
      Definition d = limb_girth(mean({"metacarpal_2_l", "metacarpal_5_l"}), "joint_l_hand", "joint_l_finger_3_1");
      add("handcircumference", "hand circumference", I::Hand, "hand_flat", tape, "-", d,
          "hull girth of the palm perpendicular to the hand's axis through the metacarpal heads II and V");
    }
    add("handlength", "hand length", I::Hand, "hand_flat", caliper, "P", distance("wrist_radial_l", "dactylion_l"),
        "straight distance stylion (radial styloid) - dactylion III");
    alias("headbreadth", "head_breadth", standing, caliper, "P");
    alias("headcircumference", "head_circumference", standing, tape, "P");
    alias("headlength", "head_length", standing, caliper, "P");
    {
      Definition d;
      d.kind = Kind::Girth;
      d.plane = PlaneKind::ThroughTwoContainingAxis;
      d.axis = Axis::X;
      d.points = {P("joint_l_ankle"), P("heel_l"), P("joint_l_ankle")};
      add("heelanklecircumference", "heel-ankle circumference", I::Foot, standing, tape, "-", d,
          "hull girth of the foot in the plane through the heel (pternion) and the ankle joint containing the "
          "left-right axis (round the heel and over the instep)");
    }
    add("heelbreadth", "heel breadth", I::Foot, standing, caliper, "-",
        breadth(Axis::X,
                [] {
                  Box b;
                  b.hi[1] = B("heel_l", 30);
                  b.hi[2] = B("heel_l", 40);
                  b.lo[0] = B("joint_l_ankle", -60);
                  b.hi[0] = B("joint_l_ankle", 60);
                  return b;
                }()),
        "left-right extent of the heel: within 40 mm of pternion (z), below it + 30 mm");
    add("hipbreadth", "hip breadth", I::Breadth, standing, caliper, "-",
        breadth(Axis::X,
                [] {
                  Box b;
                  b.lo[1] = B("crotch");
                  b.hi[1] = B("trochanterion_l", 40);
                  b.lo[0] = B("trochanterion_r", -60);
                  b.hi[0] = B("trochanterion_l", 60);
                  return b;
                }()),
        "largest left-right extent of the hips from crotch height to 40 mm above the trochanters");
    add("hipbreadthsitting", "hip breadth, sitting", I::Breadth, seated, caliper, "S",
        breadth(Axis::X,
                [] {
                  Box b;
                  b.lo[1] = B("crotch", -80);
                  b.hi[1] = B("trochanterion_l", 40);
                  b.lo[0] = B("trochanterion_r", -60);
                  b.hi[0] = B("trochanterion_l", 60);
                  return b;
                }()),
        "largest left-right extent of hips and thighs from 80 mm below the crotch to 40 mm above the trochanters "
        "(standing: the seat's spread of the flesh is not modelled)");
    add("iliocristaleheight", "iliocristale height", I::Height, standing, anthro, "P1", height("iliocristale_l"),
        "floor to iliocristale");
    add("interpupillarybreadth", "interpupillary breadth", I::Head, standing, caliper, "-",
        distance("joint_r_eye", "joint_l_eye"), "straight distance between the eye centres (pupils looking ahead)");
    v.back().ansur_scale = 0.1;
    add("interscyei", "interscye I", I::SegmentLength, standing, tape, "-",
        path({"axilla_back_l", "axilla_back_r"}), "surface path across the back between the posterior axilla points");
    add("interscyeii", "interscye II", I::SegmentLength, standing, tape, "-",
        path({"axilla_l", "axilla_back_l", "axilla_back_r", "axilla_r"}),
        "surface path armpit apex -> posterior axilla point -> across the back -> posterior axilla -> armpit apex");
    alias("kneeheightmidpatella", "knee_height", standing, anthro, "P");
    add("kneeheightsitting", "knee height, sitting", I::Height, seated, anthro, "S",
        with(height("joint_l_knee"), {seg(1, "joint_l_knee", "knee_l")}),
        "shank vertical, thigh horizontal: knee joint above the floor + knee joint to the front of the patella");
    add("lateralfemoralepicondyleheight", "lateral femoral epicondyle height", I::Height, standing, anthro, "-",
        height("femoral_epicondyle_lat_l"), "floor to the lateral femoral epicondyle");
    add("lateralmalleolusheight", "lateral malleolus height", I::Height, standing, anthro, "-",
        height("malleolus_lat_l"), "floor to the lateral malleolus");
    add("lowerthighcircumference", "lower thigh circumference", I::SmallGirth, standing, tape, "-",
        left_half(limb_girth(P("joint_l_knee"), "joint_l_upper_leg", "joint_l_knee", -70)),
        "hull girth of the left thigh perpendicular to its axis, 70 mm above the knee joint (just above the "
        "patella)");
    alias("mentonsellionlength", "face_length", standing, caliper, "P");
    add("neckcircumference", "neck circumference", I::SmallGirth, standing, tape, "-",
        limb_girth(mean({"joint_neck", "joint_head"}), "joint_neck", "joint_head"),
        "hull girth of the neck perpendicular to its axis (neck joint -> head joint), halfway up");
    alias("neckcircumferencebase", "neck_base_circumference", standing, tape, "P");
    add("overheadfingertipreachsitting", "overhead fingertip reach, sitting", I::SegmentLength, "seated_arm_raised",
        anthro, "-",
        seated_height("joint_l_shoulder", {seg(1, "joint_l_shoulder", "joint_l_elbow"),
                                           seg(1, "joint_l_elbow", "joint_l_hand"),
                                           seg(1, "joint_l_hand", "dactylion_l")}),
        "seated, arm straight up: shoulder joint above the seat + shoulder - elbow - wrist joints - dactylion");
    add("palmlength", "palm length", I::Hand, "hand_flat", caliper, "-",
        distance("wrist_radial_l", "joint_l_finger_3_1"), "straight distance stylion - middle finger knuckle joint");
    add("poplitealheight", "popliteal height", I::Height, seated, anthro, "S",
        with(height("joint_l_knee"), {seg(-1, "knee_crease_l", "joint_l_knee", 2)}),
        "shank vertical, thigh horizontal: knee joint above the floor - knee joint to the back of the knee (z)");
    add("radialestylionlength", "radiale-stylion length", I::SegmentLength, standing, caliper, "-",
        distance("radiale_l", "wrist_radial_l"), "straight distance radiale - stylion");
    {
      Definition d = horizontal_girth("acromion_l", -60);
      d.hull_all = true;
      add("shouldercircumference", "shoulder circumference", I::LargeGirth, standing, tape, "-", d,
          "horizontal hull round the trunk and both upper arms, 60 mm below the acromion (the deltoids)");
    }
    alias("shoulderelbowlength", "arm_length_shoulder_elbow", elbow, caliper, "P1");
    v.back().def = chain({seg(1, "acromion_l", "joint_l_elbow"), seg(1, "joint_l_elbow", "olecranon_l")});
    v.back().how = "elbow at 90 degrees: acromion to elbow joint + elbow joint to the olecranon's bottom";
    add("shoulderlength", "shoulder length", I::SegmentLength, standing, tape, "-",
        path({"neck_lateral_l", "acromion_l"}), "surface path lateral neck point -> acromion");
    add("sittingheight", "sitting height", I::Height, seated, anthro, "P1", seated_height("top_of_head"),
        "seated: top of the head above the seat");
    alias("sleevelengthspinewrist", "arm_length_spine_wrist", "arm_raised_elbow_flexed", tape, "N");
    alias("sleeveoutseam", "arm_length_shoulder_wrist", standing, tape, "S");
    v.back().def = path({"acromion_l", "humeral_epicondyle_lat_l", "wrist_radial_l"});
    v.back().how = "surface path acromion -> lateral humeral epicondyle -> stylion, down the outside of the arm";
    add("span", "span", I::SegmentLength, "arms_spread", "wall chart", "P",
        chain({seg(1, "dactylion_r", "joint_r_hand"), seg(1, "joint_r_hand", "joint_r_elbow"),
               seg(1, "joint_r_elbow", "joint_r_shoulder"), seg(1, "joint_r_shoulder", "joint_l_shoulder"),
               seg(1, "joint_l_shoulder", "joint_l_elbow"), seg(1, "joint_l_elbow", "joint_l_hand"),
               seg(1, "joint_l_hand", "dactylion_l")}),
        "arms straight out: dactylion - wrist - elbow - shoulder joints, across, and out the other arm");
    alias("stature", "stature", standing, anthro, "P");
    v.back().aliases.clear();  // the same id
    add("suprasternaleheight", "suprasternale height", I::Height, standing, anthro, "-", height("suprasternale"),
        "floor to suprasternale");
    add("tenthribheight", "tenth rib height", I::Height, standing, anthro, "-", height("joint_spine_2"),
        "floor to the spine-2 joint centre's height (the lower thorax; the rib has no surface landmark)");
    alias("thighcircumference", "thigh_circumference", standing, tape, "P");
    add("thighclearance", "thigh clearance", I::Height, seated, anthro, "S",
        breadth(Axis::Z,
                [] {
                  Box b;
                  b.lo[1] = B("crotch", -50);
                  b.hi[1] = B("crotch", -20);
                  b.lo[0] = B("joint_l_upper_leg", -70);
                  b.hi[0] = B("joint_l_upper_leg", 70);
                  return b;
                }()),
        "thigh horizontal: its thickness (front-to-back extent standing) 20-50 mm below the crotch");
    alias("thumbtipreach", "thumb_tip_reach", "arm_forward", "wall chart", "S");
    add("tibialheight", "tibiale height", I::Height, standing, anthro, "-", height("joint_l_knee"),
        "floor to the knee joint centre (the tibial plateau's level)");
    add("tragiontopofhead", "tragion-top of head", I::Head, standing, anthro, "-",
        distance("tragion_l", "top_of_head", Projection::Vertical), "vertical distance tragion - top of the head");
    add("trochanterionheight", "trochanterion height", I::Height, standing, anthro, "P", height("trochanterion_l"),
        "floor to trochanterion");
    alias("verticaltrunkcircumferenceusa", "vertical_trunk_circumference", standing, tape, "S");
    add("waistbacklength", "waist back length (omphalion)", I::SegmentLength, standing, tape, "-",
        distance("omphalion", "cervicale", Projection::Vertical),
        "cervicale down to omphalion height (vertical; the back's curvature is not followed)");
    add("waistbreadth", "waist breadth", I::Breadth, standing, caliper, "-",
        breadth(Axis::X, trunk_band("omphalion", B("acromion_r"), B("acromion_l"))),
        "left-right extent of the trunk within 5 mm of omphalion height");
    alias("waistcircumference", "waist_circumference", standing, tape, "P");
    add("waistdepth", "waist depth", I::Depth, standing, caliper, "-",
        breadth(Axis::Z, trunk_band("omphalion", B("acromion_r"), B("acromion_l"))),
        "front-to-back extent of the trunk within 5 mm of omphalion height");
    alias("waistfrontlengthsitting", "waist_front_length", seated, tape, "S");
    add("waistheightomphalion", "waist height (omphalion)", I::Height, standing, anthro, "P1", height("omphalion"),
        "floor to omphalion");
    alias("weightkg", "weight", standing, "scale", "P1");
    v.back().ansur_scale = 0.1;
    add("wristcircumference", "wrist circumference", I::SmallGirth, standing, tape, "-",
        searched_limb_girth(P("joint_l_hand"), "joint_l_elbow", "joint_l_hand", Search::Min, B("joint_l_hand", -50),
                            B("joint_l_hand", -5)),
        "smallest hull girth of the forearm perpendicular to its axis within 50 mm above the wrist joint");
    add("wristheight", "wrist height", I::Height, standing, anthro, "-",
        with(height("joint_l_shoulder"), {seg(-1, "joint_l_shoulder", "joint_l_elbow"),
                                          seg(-1, "joint_l_elbow", "joint_l_hand")}),
        "arm hanging: shoulder joint height - upper arm - forearm (shoulder - elbow - wrist joints)");

    // The body parts each girth and breadth takes (with the rig's part labels).
    const std::map<std::string, std::vector<std::string>> parts = {
        {"abdominalextensiondepthsitting", {"torso"}},
        {"anklecircumference", {"shank_l", "foot_l"}},
        {"balloffootcircumference", {"foot_l"}},
        {"bicepscircumferenceflexed", {"upper_arm_l", "shoulder_l"}},
        {"buttockcircumference", kHips},
        {"buttockdepth", kHips},
        {"calfcircumference", {"shank_l"}},
        {"chestbreadth", kTrunk},
        {"chestcircumference", kTrunk},
        {"chestdepth", kTrunk},
        {"earbreadth", {"head"}},
        {"earlength", {"head"}},
        {"earprotrusion", {"head"}},
        {"forearmcircumferenceflexed", {"forearm_l"}},
        {"handcircumference", {"hand_l"}},
        {"heelanklecircumference", {"foot_l", "shank_l"}},
        {"heelbreadth", {"foot_l"}},
        {"hipbreadth", kHips},
        {"hipbreadthsitting", kHips},
        {"lowerthighcircumference", {"thigh_l", "shank_l"}},
        {"neckcircumference", {"neck", "head"}},
        {"thighcircumference", {"thigh_l"}},
        {"thighclearance", {"thigh_l"}},
        {"waistbreadth", {"torso"}},
        {"waistcircumference", {"torso"}},
        {"waistdepth", {"torso"}},
        {"wristcircumference", {"forearm_l", "hand_l"}},
    };
    for (auto& it : v) {
      const auto at = parts.find(it.id);
      if (at != parts.end()) it.def.parts = at->second;
    }

    // The thesis' items that ANSUR II does not measure, as the thesis defines them.
    for (const char* id : {"armscye_circumference", "chest_girth_at_scye", "spine_to_shoulder", "spine_to_elbow"}) {
      ItemDef it = standard(id);
      it.ansur_column = "";
      it.posture = standing;
      it.instrument = tape;
      v.push_back(std::move(it));
    }
    return v;
  }();
  return items;
}

}  // namespace mnk::measure
