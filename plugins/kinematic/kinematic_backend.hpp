#pragma once
// The kinematic backend (`--backend kinematic`): like ros2_control's mock hardware, a world for
// fast tests and dry runs of .act files, never the default and never a stand-in for the physics.
//
// - The arm reaches every commanded pose at once, but never through an object: whatever is below
//   the hand (or below what it holds) stops it, and the arm's stiffness turns the blocked motion
//   into an external force along z, as the impedance law would (eq. 2.13 with F_cmd).
// - The hand's joints move at their commanded speed. Closing by velocity on an object within the
//   fingers grips it after a short squeeze: the pads report force and the object moves with the
//   hand. Opening lets it go; it falls freely onto whatever is below. What rests on (or in) a held
//   object is carried with it, and falls off once the hand tilts it past 45° (a board unloaded,
//   a bottle poured). A held object turns with the hand: a vessel turned upside down covers what
//   fits under its opening (put over) instead of landing on it.
// - A held open vessel lowered onto loose content of another container that fits through its
//   opening scoops it up (load, pipette): the content is then carried in the vessel.
// - A held knife pressed with force F on a cuttable object and drawn sideways sinks into it by
//   F·stroke / (cut_resistance · thickness); through, it pushes the object and the one it
//   touches at the side apart by a kerf (cut away). The kinematic world splits nothing into pieces.
// - Pressing on top of an object and moving sideways drags it along until it meets another one.
// - Objects are boxes for geometry (their shape's bounding box, turned by their yaw); vision
//   reports their positions with seeded Gaussian noise and their surface distances exactly.
// - A replay draws the hand as one box at the end effector (this world has no arm links) and
//   each object as its box.

#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "lam/core/backend.hpp"
#include "lam/core/motion/force_control.hpp"

namespace lam::kinematic {

struct Body {
  std::string name;
  std::string cls;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre
  double yaw = 0.0;
  Eigen::Vector3d half = Eigen::Vector3d::Constant(0.01);  ///< half extents before the yaw
  bool elongated = false;
  bool open_top = false;  ///< a vessel: things can go inside
  bool inverted = false;  ///< a vessel turned upside down: its opening faces down
  double wall = 0.0;
  bool blade = false;           ///< a knife
  double cut_resistance = 0.0;  ///< N/m; 0: not cuttable
  double cut_depth = 0.0;       ///< how far a blade has sunk into it
  std::optional<Eigen::Vector3d> handle;  ///< a handle's middle, body frame (it sticks out of the -x end)
  Eigen::Vector3d handle_half = Eigen::Vector3d::Zero();
  int view_id = 0;  ///< the replay's name for it (SimulationControl::view_poses); a cut piece gets a new one
  std::string color;

  /// The handle's middle in the world, if it has one.
  std::optional<Eigen::Vector3d> handle_position() const;

  bool opens_up() const { return open_top && !inverted; }
  bool opens_down() const { return open_top && inverted; }

  /// The half extents of the axis-aligned box around the body, its yaw applied.
  Eigen::Vector3d box() const;
  /// The half extents, about its centre, of a box around the body and its handle (what vision
  /// reports: a hand on the handle is at the object).
  Eigen::Vector3d extent() const;
  double top() const { return position.z() + half.z(); }
  double bottom() const { return position.z() - half.z(); }
};

/// The distance between the surfaces of two bodies' boxes (0 when they touch or overlap).
double surface_distance(const Body& a, const Body& b);

class KinematicBackend : public Backend, public SimulationControl {
 public:
  KinematicBackend();
  ~KinematicBackend() override;

  void load(const WorldSpec& spec) override;
  void step(double dt) override;
  double time() const override { return time_; }
  ArmDriver& arm() override;
  HandDriver& hand() override;
  Perception& perception() override;
  SimulationControl* simulation() override { return this; }

  // SimulationControl
  std::vector<std::string> objects() const override;
  void apply_fault(const Call& operation) override;
  /// The hand as one box at the end effector, and each object as the box this world knows it by.
  std::vector<ViewPose> view_poses() const override;
  ViewBody view_body(int id) const override;

  /// What an object rests on (or is in), from the contacts: what the perception reports.
  std::optional<std::string> support_of(const std::string& object) const;

  /// For tests: the true state.
  const Body* body(const std::string& name) const;
  const std::string& held() const { return held_; }

  static constexpr double kStiffness = 1500.0;  ///< N/m, the arm's Cartesian stiffness along z
  static constexpr double kMaxSpeed = 1.5;      ///< m/s, the fastest the hand moves
  static constexpr double kSpillAngle = M_PI / 4;  ///< tilt of a held carrier that lets its load go
  /// Tilts between which a held vessel lies on its side: it takes in, mouth first, loose content
  /// it meets in a container (load's scoop), and holds it until it turns mouth down.
  static constexpr double kOnItsSide[2] = {M_PI / 3, 2 * M_PI / 3};
  static constexpr double kKerf = 0.02;            ///< m: how far a cut pushes the two sides apart

 private:
  class Arm;
  class Hand;
  class Vision;
  friend class Arm;
  friend class Hand;
  friend class Vision;

  Body* find(const std::string& name);
  /// The highest surface under a footprint (x, y, half extents), ignoring some bodies. A probe
  /// that is a vessel opening downwards passes over what fits under its opening.
  double surface_below(const Eigen::Vector3d& centre, const Eigen::Vector3d& box, const std::string& ignore,
                       std::string* on = nullptr, const std::vector<Body*>& also_ignore = {},
                       const Body* probe = nullptr) const;
  /// Whether `content` lies in an open container (other than `except`) and fits through `vessel`'s opening.
  bool scoopable(const Body& content, const Body& vessel, const Eigen::Vector3d& vessel_centre) const;
  /// A held blade pressing on `body` while moving `stroke` sideways with force `force`.
  void saw(Body& body, double force, double stroke);
  /// A falling body whose centre is over a vessel's opening it fits through moves in over the rim.
  void slide_into_opening(Body& body);
  /// Cuts an elongated body in two across its axis under the held blade.
  void split(const std::string& name);
  void drop(Body& body);  ///< lets a body fall onto what is below it
  void move_arm(double dt);
  void move_hand(double dt);
  void release();
  void fall(double dt);
  /// The objects resting on (or in) a body.
  std::vector<Body*> carried_by(const Body& carrier);

  std::vector<Body> bodies_;
  static constexpr double kForceIntegralLimit = 60.0;  ///< N eq. 2.14's integral may add: 4 cm of spring
  motion::ForceController force_control_{0.0, 0.0};    ///< eq. 2.14, with the robot's gains from load()
  std::string pending_split_;             ///< a body sawn through this step, split after it
  std::map<std::string, int> pieces_;     ///< pieces cut off each body so far
  int next_view_id_ = 1;                  ///< 0 is the hand
  std::map<int, Body> view_bodies_;       ///< every body there has been, as it was made, by view id
  double time_ = 0.0;
  std::mt19937 rng_;
  double position_noise_ = 0.0, yaw_noise_ = 0.0;

  // Arm
  motion::Pose ee_, commanded_;
  Eigen::Vector3d force_cmd_ = Eigen::Vector3d::Zero(), external_ = Eigen::Vector3d::Zero(), velocity_ = Eigen::Vector3d::Zero();
  std::string pressed_;  ///< the body the hand presses on from the top, if any

  // Hand: its joints as the robot's preshapes give them (an angle: a finger that turns; a length:
  // one that slides), `fingers` fingers with a pad each where the hand has tactile pads.
  std::vector<HandJoint> joints_;
  int fingers_ = 2;
  bool tactile_ = true;
  std::vector<double> q_, q_target_, qdot_;
  double q_speed_ = 0.5;
  bool velocity_mode_ = false, closing_ = false;
  int lead_ = -1;  ///< the joint that leads the closing (lam/core/grip.hpp)
  std::string held_;
  std::vector<std::pair<std::string, double>> falling_;  ///< released objects and their speed
  std::vector<std::string> taken_in_;  ///< what the held vessel took in lying on its side: it moves with it
  Eigen::Quaterniond grip_orientation_ = Eigen::Quaterniond::Identity();
  double grip_yaw_ = 0.0;  ///< the held body's yaw when grasped
  Eigen::Vector3d held_offset_ = Eigen::Vector3d::Zero();
  double closed_since_contact_ = 0.0;
  std::vector<double> grip_at_, grip_speeds_;  ///< the joints where, and how, they closed on what they hold
  double grip_direction_ = 1.0;                ///< the leading joint's closing direction, ±1

  std::unique_ptr<Arm> arm_;
  std::unique_ptr<Hand> hand_;
  std::unique_ptr<Vision> vision_;
};

}  // namespace lam::kinematic
