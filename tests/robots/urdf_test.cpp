// The robot models of robots/: what urdfdom reads from them is what the published data say.

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>

namespace {

constexpr double kDeg = M_PI / 180.0;

urdf::ModelInterfaceSharedPtr load(const char* path) {
  auto model = urdf::parseURDFFile(std::string(LAM_SOURCE_DIR) + "/" + path);
  if (!model) throw std::runtime_error(std::string("cannot parse ") + path);
  return model;
}

double total_mass(const urdf::ModelInterface& m) {
  double sum = 0.0;
  for (const auto& [name, link] : m.links_) {
    if (link->inertial) sum += link->inertial->mass;
  }
  return sum;
}

/// The arm as a KDL chain built from urdfdom's joints (kdl_parser would pull in ROS 1).
KDL::Chain arm_chain(const urdf::ModelInterface& m) {
  KDL::Chain chain;
  for (urdf::LinkConstSharedPtr link = m.getLink("lwr_base"); link && !link->child_joints.empty();) {
    const urdf::JointSharedPtr& j = link->child_joints.front();
    const auto& p = j->parent_to_joint_origin_transform.position;
    const KDL::Frame origin(KDL::Vector(p.x, p.y, p.z));
    const KDL::Joint joint = j->type == urdf::Joint::REVOLUTE
                                 ? KDL::Joint(j->name, origin.p, KDL::Vector(j->axis.x, j->axis.y, j->axis.z), KDL::Joint::RotAxis)
                                 : KDL::Joint(j->name, KDL::Joint::Fixed);
    chain.addSegment(KDL::Segment(j->child_link_name, joint, origin));
    link = m.getLink(j->child_link_name);
  }
  return chain;
}

TEST(KukaLwr4, JointsHaveThePublishedAxesLimitsAndOffsets) {
  const auto m = load("robots/kuka_lwr4/lwr4.urdf");
  const std::vector<std::string> names = {"lwr_a1", "lwr_a2", "lwr_a3", "lwr_a4", "lwr_a5", "lwr_a6", "lwr_a7"};
  const std::vector<urdf::Vector3> axes = {{0, 0, 1}, {0, -1, 0}, {0, 0, 1}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, 1}};
  const std::vector<double> limits = {170, 120, 170, 120, 170, 120, 170};
  const std::vector<double> speeds = {110, 110, 128, 128, 204, 184, 184};
  const std::vector<double> torques = {176, 176, 100, 100, 100, 38, 38};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto j = m->getJoint(names[i]);
    ASSERT_TRUE(j) << names[i];
    EXPECT_EQ(j->type, urdf::Joint::REVOLUTE);
    EXPECT_EQ(j->axis.x, axes[i].x) << names[i];
    EXPECT_EQ(j->axis.y, axes[i].y) << names[i];
    EXPECT_EQ(j->axis.z, axes[i].z) << names[i];
    EXPECT_NEAR(j->limits->upper, limits[i] * kDeg, 1e-5);
    EXPECT_NEAR(j->limits->lower, -limits[i] * kDeg, 1e-5);
    EXPECT_NEAR(j->limits->velocity, speeds[i] * kDeg, 1e-5);
    EXPECT_EQ(j->limits->effort, torques[i]);
  }
  // Base to shoulder 0.3105, shoulder to elbow 0.40, elbow to wrist 0.39, wrist to flange 0.078.
  auto z = [&](const char* joint) { return m->getJoint(joint)->parent_to_joint_origin_transform.position.z; };
  EXPECT_NEAR(z("lwr_a1") + z("lwr_a2"), 0.3105, 1e-9);
  EXPECT_NEAR(z("lwr_a3") + z("lwr_a4"), 0.40, 1e-9);
  EXPECT_NEAR(z("lwr_a5") + z("lwr_a6"), 0.39, 1e-9);
  EXPECT_NEAR(z("lwr_a7"), 0.078, 1e-9);
  const double mass = total_mass(*m) - m->getLink("lwr_base")->inertial->mass;
  EXPECT_GE(mass, 13.0);
  EXPECT_LE(mass, 16.0);
}

TEST(KukaLwr4, ForwardKinematicsFromTheUrdfReachesAsPublished) {
  const auto m = load("robots/kuka_lwr4/lwr4.urdf");
  const KDL::Chain chain = arm_chain(*m);
  ASSERT_EQ(chain.getNrOfJoints(), 7u);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::JntArray q(7);
  KDL::Frame flange;
  ASSERT_GE(fk.JntToCart(q, flange), 0);
  EXPECT_NEAR(flange.p.z(), 0.3105 + 0.40 + 0.39 + 0.078 + 0.02, 1e-9);  // straight up
  q(1) = -90 * kDeg;  // the shoulder turns the arm forward (axis -y): the rest lies along +x
  ASSERT_GE(fk.JntToCart(q, flange), 0);
  EXPECT_NEAR(flange.p.x(), 0.40 + 0.39 + 0.078 + 0.02, 1e-9);
  EXPECT_NEAR(flange.p.z(), 0.3105, 1e-9);
}

TEST(SchunkSdh2, ThreeFingersOnATriangleWithSevenJointsAndSixPads) {
  const auto m = load("robots/schunk_sdh2/sdh2.urdf");
  int actuated = 0, mimic = 0, pads = 0;
  for (const auto& [name, j] : m->joints_) {
    if (j->type != urdf::Joint::REVOLUTE) continue;
    if (j->mimic) ++mimic;
    else ++actuated;
  }
  EXPECT_EQ(actuated, 7);  // q0 turns fingers 1 and 2, then three times proximal and distal flexion
  EXPECT_EQ(mimic, 1);     // finger 2's turn mirrors finger 1's
  EXPECT_EQ(m->getJoint("sdh_knuckle_f2")->mimic->multiplier, -1.0);
  EXPECT_NEAR(m->getJoint("sdh_knuckle")->limits->upper, 90 * kDeg, 1e-5);
  for (const char* f : {"f1", "f2", "f3"}) {
    for (const char* seg : {"proximal", "distal"}) {
      const auto j = m->getJoint(std::string("sdh_") + f + "_" + seg);
      ASSERT_TRUE(j);
      EXPECT_NEAR(j->limits->lower, -90 * kDeg, 1e-5);
      EXPECT_NEAR(j->limits->upper, 90 * kDeg, 1e-5);
      if (m->getLink(std::string("sdh_") + f + "_" + seg + "_pad")) ++pads;
    }
    EXPECT_NEAR(m->getJoint(std::string("sdh_") + f + "_distal")->parent_to_joint_origin_transform.position.z, 0.0865, 1e-9);
  }
  EXPECT_EQ(pads, 6);
  // The finger bases form an equilateral triangle with 66 mm sides.
  auto base = [&](const char* joint) { return m->getJoint(joint)->parent_to_joint_origin_transform.position; };
  const auto a = base("sdh_knuckle"), b = base("sdh_knuckle_f2"), c = base("sdh_f3_mount");
  auto dist = [](const urdf::Vector3& p, const urdf::Vector3& q) { return std::hypot(p.x - q.x, p.y - q.y); };
  EXPECT_NEAR(dist(a, b), 0.066, 1e-4);
  EXPECT_NEAR(dist(b, c), 0.066, 1e-4);
  EXPECT_NEAR(dist(c, a), 0.066, 1e-4);
  EXPECT_NEAR(total_mass(*m), 1.95, 0.01);
}

/// The direction a finger's pads face (its -y axis, towards which flexion closes it), in the palm
/// frame, with the knuckle at q0 and the fingers straight.
Eigen::Vector2d pad_direction(const urdf::ModelInterface& m, const char* knuckle, double q0) {
  const auto j = m.getJoint(knuckle);
  const auto& r = j->parent_to_joint_origin_transform.rotation;
  Eigen::Quaterniond rot(r.w, r.x, r.y, r.z);
  if (j->type == urdf::Joint::REVOLUTE) {
    const double q = j->mimic ? j->mimic->multiplier * q0 : q0;
    rot = rot * Eigen::AngleAxisd(q, Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z));
  }
  const Eigen::Vector3d d = rot * Eigen::Vector3d(0, -1, 0);
  return {d.x(), d.y()};
}
Eigen::Vector2d base_position(const urdf::ModelInterface& m, const char* knuckle) {
  const auto& p = m.getJoint(knuckle)->parent_to_joint_origin_transform.position;
  return {p.x, p.y};
}

TEST(SchunkSdh2, TheKnuckleTurnsFingersOneAndTwoFromFacingTheThumbToTheCentreToEachOther) {
  const auto m = load("robots/schunk_sdh2/sdh2.urdf");
  const char* joints[3] = {"sdh_knuckle", "sdh_knuckle_f2", "sdh_f3_mount"};
  const Eigen::Vector2d thumb = pad_direction(*m, "sdh_f3_mount", 0.0);
  EXPECT_NEAR(thumb.dot(-base_position(*m, "sdh_f3_mount").normalized()), 1.0, 1e-6);  // thumb faces the centre
  for (int f = 0; f < 2; ++f) {
    EXPECT_NEAR(pad_direction(*m, joints[f], 0.0).dot(-thumb), 1.0, 1e-6) << joints[f];  // q0 = 0: facing the thumb
    EXPECT_NEAR(pad_direction(*m, joints[f], 60 * kDeg).dot(-base_position(*m, joints[f]).normalized()), 1.0, 1e-6)
        << joints[f];  // 60°: the centre
  }
  EXPECT_NEAR(pad_direction(*m, joints[0], 90 * kDeg).dot(pad_direction(*m, joints[1], 90 * kDeg)), -1.0, 1e-6);
}

}  // namespace
