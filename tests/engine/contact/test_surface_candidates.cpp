// The nodes a body offers an analytic surface (ContactPair::candidates, set
// up in setup/build_model.cpp from each node's own element faces) must be
// exactly the nodes of the body's boundary facets as extract_boundary finds
// them with its mesh-wide face sort, for each element family; and the
// contacts found from them, in parallel, are the penetrating candidates in
// node order (a plane cut into a block at rest: interior nodes below it are
// not candidates, as they meet a surface only through the boundary).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "contact/contact.hpp"
#include "model/boundary.hpp"
#include "setup/build_model.hpp"
#include "test_support.hpp"

namespace impact {
namespace {

Model block(Dimension dim, const std::string& element) {
  SceneDef def = test::block_scene(dim, Vec3(0.03, 0.02, 0.01), {6, 4, 3});
  def.bodies[0].element = element;
  test::add_plane(def, "floor", Vec3(0, 0.006, 0), Vec3(0, 1, 0), 0.0);
  // The plane cuts the block on purpose (setup/initial_penetration.cpp).
  def.contacts.back().allow_initial_penetration = true;
  return build_model(def);
}

TEST(SurfaceCandidates, AreTheNodesOfTheBoundaryFacets) {
  const std::vector<std::pair<Dimension, std::string>> cases{{Dimension::three_d, "hex8"},
                                                             {Dimension::three_d, "tet4"},
                                                             {Dimension::plane_strain, "quad4"},
                                                             {Dimension::plane_strain, "tri3"}};
  for (const auto& [dim, element] : cases) {
    const Model m = block(dim, element);
    ASSERT_EQ(m.contacts.size(), 1u);
    const Body& body = m.bodies[m.contacts[0].a];
    std::set<int> expected;
    for (const auto& f : body_boundary(m, body).facets)
      for (int k = 0; k < 4 && f[k] >= 0; ++k) expected.insert(body.first_node + f[k]);
    const std::vector<int>& got = m.contacts[0].candidates;
    EXPECT_EQ(std::vector<int>(expected.begin(), expected.end()), got) << element;
    // The count itself: a 6 x 4 x 3 box has 7 * 5 * 4 - 5 * 3 * 2 = 110
    // boundary nodes of 140 (interior nodes exist, so the list is a
    // real subset), the 6 x 4 rectangle 7 * 5 - 5 * 3 = 20 of 35.
    EXPECT_EQ(got.size(), dim == Dimension::three_d ? 110u : 20u) << element;
  }
}

TEST(SurfaceCandidates, GiveThePenetratingCandidatesInNodeOrder) {
  Model m = block(Dimension::three_d, "hex8");
  // The plane at y = 6 mm cuts the 20 mm block: the node layers at y = 0
  // and 5 mm are below it (gap < 0, at rest).
  StepTimes st;
  st.dt_next = 1e-7;
  for (Vec3& v : m.state.v_star) v.setZero();
  std::vector<ContactPoint> out;
  ContactWorkspace ws;
  detect_contacts(m, st, out, ws);
  std::vector<int> expected;
  for (int i : m.contacts[0].candidates)
    if (m.state.x[i].y() < 0.006) expected.push_back(i);
  std::vector<int> got;
  for (const ContactPoint& c : out) got.push_back(c.node);
  EXPECT_EQ(got, expected);
  // The two layers of 7 x 4 nodes less the 5 x 2 interior ones of the second.
  EXPECT_EQ(got.size(), 2u * 7 * 4 - 5 * 2);
}

}  // namespace
}  // namespace impact
