// The IIC C API: round trip through handles, float32 storage, blends, handles, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "iic_test_util.h"
#include "manikin/manikin.h"
#include "support/test_data.h"

namespace mnk::test {
namespace {

struct Api {
  TriMesh m = torus(20, 10, 1.0, 0.3);
  mnk_mesh* mesh = nullptr;
  mnk_iic_topology* topo = nullptr;
  Api() {
    EXPECT_EQ(mnk_mesh_new(&mesh, m.V.data(), m.vertex_count(), m.F.data(), m.face_count()), MNK_OK);
    EXPECT_EQ(mnk_iic_topology_new(&topo, mesh), MNK_OK);
  }
  ~Api() {
    mnk_iic_topology_free(topo);
    mnk_mesh_free(mesh);
  }
};

MatrixX3d decode(mnk_iic_decoder* dec, const mnk_iic_coords* c, const mnk_iic_handles* h, size_t nv,
                 mnk_iic_decode_report* rep = nullptr) {
  MatrixX3d V(static_cast<Eigen::Index>(nv), 3);
  EXPECT_EQ(mnk_iic_decode(dec, c, nullptr, h, V.data(), nv * 3, nullptr, rep), MNK_OK) << mnk_error_last()->message;
  return V;
}

TEST(IicCapi, RoundTripPlacedByHandles) {
  Api a;
  const size_t nv = a.m.vertex_count();
  ASSERT_EQ(mnk_iic_topology_vertex_count(a.topo), nv);
  ASSERT_EQ(mnk_iic_topology_face_count(a.topo), a.m.face_count());
  const size_t ne = mnk_iic_topology_edge_count(a.topo);
  ASSERT_EQ(ne, nv + a.m.face_count());  // genus 1: V - E + F = 0
  std::vector<int32_t> edges(2 * ne), faces(2 * ne);
  ASSERT_EQ(mnk_iic_topology_edges(a.topo, edges.data(), edges.size(), nullptr), MNK_OK);
  ASSERT_EQ(mnk_iic_topology_edge_faces(a.topo, faces.data(), faces.size(), nullptr), MNK_OK);
  EXPECT_LT(edges[0], edges[1]);

  mnk_iic_coords* c = nullptr;
  ASSERT_EQ(mnk_iic_encode(&c, a.topo, a.m.V.data(), nv, MNK_IIC_FLOAT64), MNK_OK);
  ASSERT_EQ(mnk_iic_coords_edge_count(c), ne);
  std::vector<double> values(3 * ne);
  ASSERT_EQ(mnk_iic_coords_values(c, values.data(), values.size(), nullptr), MNK_OK);
  EXPECT_NEAR(values[0], (a.m.V.row(edges[1]) - a.m.V.row(edges[0])).norm(), 1e-14);

  mnk_iic_frame_handle fh{};
  fh.face = 0;
  fh.hard = 1;
  fh.weight = 1;
  ASSERT_EQ(mnk_iic_face_frame(fh.frame, a.topo, a.m.V.data(), nv, 0), MNK_OK);
  mnk_iic_position_handle ph{};
  ph.vertex = 0;
  ph.hard = 1;
  for (int k = 0; k < 3; ++k) ph.position[k] = a.m.V(0, k);
  mnk_iic_handles h = MNK_IIC_HANDLES_INIT;
  h.frames = &fh;
  h.n_frames = 1;
  h.positions = &ph;
  h.n_positions = 1;

  mnk_iic_decoder* dec = nullptr;
  ASSERT_EQ(mnk_iic_decoder_new(&dec, a.topo), MNK_OK);
  mnk_iic_decode_report rep = MNK_IIC_DECODE_REPORT_INIT;
  const MatrixX3d V = decode(dec, c, &h, nv, &rep);
  EXPECT_LE((V - a.m.V).cwiseAbs().maxCoeff(), 1e-6 * bbox_diagonal(a.m.V));
  EXPECT_EQ(rep.used_direct, 0);
  EXPECT_LT(rep.length_error, 1e-9);

  // Float32 storage decodes close to the mesh as well.
  mnk_iic_coords* cf = nullptr;
  ASSERT_EQ(mnk_iic_encode(&cf, a.topo, a.m.V.data(), nv, MNK_IIC_FLOAT32), MNK_OK);
  EXPECT_EQ(mnk_iic_coords_storage(cf), MNK_IIC_FLOAT32);
  EXPECT_LE((decode(dec, cf, &h, nv) - a.m.V).cwiseAbs().maxCoeff(), 1e-4 * bbox_diagonal(a.m.V));

  // A blend of a set with itself is the set; mixed storage is allowed.
  const mnk_iic_coords* sets[2] = {c, cf};
  const double w[2] = {0.25, 0.75};
  mnk_iic_coords* b = nullptr;
  ASSERT_EQ(mnk_iic_blend(&b, sets, w, 2, MNK_IIC_FLOAT64), MNK_OK);
  std::vector<double> bv(3 * ne);
  ASSERT_EQ(mnk_iic_coords_values(b, bv.data(), bv.size(), nullptr), MNK_OK);
  for (size_t k = 0; k < bv.size(); k += 3) EXPECT_NEAR(bv[k], values[k], 1e-6);

  // The decoder keeps the topology alive.
  mnk_iic_coords_free(b);
  mnk_iic_coords_free(cf);
  mnk_iic_coords_free(c);
  mnk_iic_decoder_free(dec);
}

TEST(IicCapi, ErrorsAndBuffers) {
  Api a;
  const size_t nv = a.m.vertex_count();
  mnk_iic_coords* c = nullptr;
  EXPECT_EQ(mnk_iic_encode(&c, a.topo, a.m.V.data(), nv - 1, MNK_IIC_FLOAT64), MNK_EINVAL);
  EXPECT_EQ(c, nullptr);
  EXPECT_EQ(mnk_iic_encode(&c, a.topo, a.m.V.data(), nv, 7), MNK_EINVAL);
  EXPECT_EQ(mnk_iic_encode(&c, nullptr, a.m.V.data(), nv, MNK_IIC_FLOAT64), MNK_EINVAL);
  ASSERT_EQ(mnk_iic_encode(&c, a.topo, a.m.V.data(), nv, MNK_IIC_FLOAT64), MNK_OK);

  mnk_iic_decoder* dec = nullptr;
  ASSERT_EQ(mnk_iic_decoder_new(&dec, a.topo), MNK_OK);
  size_t needed = 0;
  EXPECT_EQ(mnk_iic_decode(dec, c, nullptr, nullptr, nullptr, 0, &needed, nullptr), MNK_EBUFS);
  EXPECT_EQ(needed, 3 * nv);
  std::vector<double> V(needed);
  mnk_iic_decode_options o = MNK_IIC_DECODE_OPTIONS_INIT;
  o.cg_tolerance = 0.5;
  EXPECT_EQ(mnk_iic_decode(dec, c, &o, nullptr, V.data(), V.size(), nullptr, nullptr), MNK_EINVAL);
  EXPECT_NE(std::string(mnk_error_last()->message).find("cg_tolerance"), std::string::npos);
  ASSERT_EQ(mnk_iic_decode_options_init(&o, MNK_IIC_DECODE_OPTIONS_VERSION), MNK_OK);
  o.version = 99;
  EXPECT_EQ(mnk_iic_decode(dec, c, &o, nullptr, V.data(), V.size(), nullptr, nullptr), MNK_EVERSION);

  // Weights must sum to 1; a set from another topology is refused.
  const mnk_iic_coords* sets[2] = {c, c};
  const double bad_w[2] = {0.5, 0.6};
  mnk_iic_coords* b = nullptr;
  EXPECT_EQ(mnk_iic_blend(&b, sets, bad_w, 2, MNK_IIC_FLOAT64), MNK_EINVAL);
  const TriMesh s = icosphere(1);
  mnk_mesh* sm = nullptr;
  mnk_iic_topology* st = nullptr;
  ASSERT_EQ(mnk_mesh_new(&sm, s.V.data(), s.vertex_count(), s.F.data(), s.face_count()), MNK_OK);
  ASSERT_EQ(mnk_iic_topology_new(&st, sm), MNK_OK);
  mnk_iic_coords* other = nullptr;
  ASSERT_EQ(mnk_iic_encode(&other, st, s.V.data(), s.vertex_count(), MNK_IIC_FLOAT64), MNK_OK);
  const mnk_iic_coords* mixed[2] = {c, other};
  const double w[2] = {0.5, 0.5};
  EXPECT_EQ(mnk_iic_blend(&b, mixed, w, 2, MNK_IIC_FLOAT64), MNK_ETOPOLOGY);
  EXPECT_EQ(mnk_iic_decode(dec, other, nullptr, nullptr, V.data(), V.size(), nullptr, nullptr), MNK_ETOPOLOGY);

  // NaN coordinates, a handle outside the mesh.
  std::vector<double> raw(3 * mnk_iic_topology_edge_count(a.topo), 1.0);
  raw[4] = std::nan("");
  EXPECT_EQ(mnk_iic_coords_new(&b, a.topo, raw.data(), raw.size() / 3, MNK_IIC_FLOAT64), MNK_EINVAL);
  mnk_iic_position_handle ph{};
  ph.vertex = static_cast<int32_t>(nv);
  ph.hard = 1;
  mnk_iic_handles h = MNK_IIC_HANDLES_INIT;
  h.positions = &ph;
  h.n_positions = 1;
  EXPECT_EQ(mnk_iic_decode(dec, c, nullptr, &h, V.data(), V.size(), nullptr, nullptr), MNK_EINVAL);

  // A non-manifold mesh has no IIC topology.
  const double pv[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  const int32_t pf[] = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  mnk_mesh* nm = nullptr;
  mnk_iic_topology* nt = nullptr;
  ASSERT_EQ(mnk_mesh_new(&nm, pv, 5, pf, 3), MNK_OK);
  EXPECT_EQ(mnk_iic_topology_new(&nt, nm), MNK_EMESH);
  EXPECT_EQ(nt, nullptr);

  mnk_iic_topology_free(nullptr);
  mnk_iic_coords_free(nullptr);
  mnk_iic_decoder_free(nullptr);
  mnk_mesh_free(nm);
  mnk_iic_coords_free(other);
  mnk_iic_topology_free(st);
  mnk_mesh_free(sm);
  mnk_iic_decoder_free(dec);
  mnk_iic_coords_free(c);
}

}  // namespace
}  // namespace mnk::test
