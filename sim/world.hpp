#pragma once
// The ODE world behind the simulation backend (docs/simulation.md): its state, and the parts that
// act on it, one file each —
//   robot_builder.cpp  bodies, hinges and sliders from the URDF models; the start posture
//   objects.cpp        objects from their classes; resting heights, bounding boxes, vessels, gaps, supports
//   liquids.cpp        liquids as particles
//   control.cpp        the control step: the arm's impedance law, the hand's drives, one physics step
//   contacts.cpp       collisions and what they are felt as: pads, the wrist sensor, touching, support
//   grasp.cpp          the grasp attachment that holds what two fingers press from opposite sides
//   cutting.cpp        a held blade sawing through a cuttable object
//   bonds.cpp          parts joined to their whole until the load on the joint breaks it
//   threads.cpp        lids screwed onto vessels: a slide that follows the turn
//   drivers.cpp        the arm and hand drivers the engine commands
//   vision.cpp         what the simulated camera reports
//   faults.cpp         the fault operations of a task (ode_backend.cpp's apply_fault)
//   view.cpp           the bodies and shapes a replay draws (ode_backend.cpp's view_poses, view_body)

#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <ode/ode.h>

#include "arm_controller.hpp"
#include "lam/core/backend.hpp"
#include "lam/core/motion/force_control.hpp"
#include "lam/core/object_model.hpp"
#include "ode_backend.hpp"
#include "ode_util.hpp"
#include "robot_model.hpp"

namespace lam::sim {

inline constexpr double kStep = OdeBackend::kStep;
inline constexpr unsigned kRobotBits = 1, kObjectBits = 2, kTableBits = 4;
inline constexpr std::size_t kMaxContacts = 4096;  // contact joints with force feedback per step
inline constexpr int kContactsPerPair = 4;         // enough for a face resting on a face
// Sweeps of ODE's iterative solver a step (docs/simulation.md, "The solver"): 30 in general; 300
// while the hand touches an object it does not hold, where friction must hold through a chain of
// contacts (pads on the object, the object on the table) and fewer sweeps let the object creep.
inline constexpr int kSolverSweeps = 30;
inline constexpr int kPressingSolverSweeps = 300;
inline constexpr double kPadFriction = 1.0;        // rubber pads
inline constexpr double kRobotFriction = 0.5;
inline constexpr double kAttachForce = 0.3;       // N on a finger's pads before it counts as pressing
inline constexpr double kReleaseForce = 0.05;     // N on all pads below which the grip has let go
// How far past where a holding joint stopped it keeps pushing to, the way it closed, and how fast
// it moves at most: it squeezes, it does not strike. Per joint kind: turning fingers, sliding ones.
inline constexpr double kHoldSqueeze[2] = {0.15, 0.01};  // rad, m
inline constexpr double kHoldSpeed[2] = {0.2, 0.02};      // rad/s, m/s
inline constexpr double kWristFilter = 0.01;      // s, the force sensor's low-pass time constant
inline constexpr double kReferenceJump = 0.002;  // m the pose reference moves in one step only when it jumps
inline constexpr double kForceIntegralLimit = 60.0;  // N the force loop's integral may add to arm_exert: 4 cm of spring
inline constexpr double kTactileFilter = 0.01;    // s, the pads' low-pass time constant
inline constexpr double kLeaveVessel = 0.01;      // m beyond a vessel's rim or wall an object in it must go to be out
inline constexpr double kRollingFriction = 0.01;  // m: rolling torque per newton of normal force
inline constexpr double kBehindVessel = 0.05;     // m vision reports between what is in a vessel and what is outside it
inline constexpr double kNearGap = 0.05;          // m: bounding boxes nearer than this are looked at shape by shape
inline constexpr double kSawFilter = 0.05;        // s, the low-pass on the blade's force and stroke speed
inline constexpr double kMaxSawSpeed = 0.2;       // m/s
/// m/s: no body on a table goes this fast (a thing dropped from a metre lands at 4.4 m/s); one that
/// does is the solver blowing up, not physics. A liquid's drop is not watched: one spat out of a
/// bottle's neck at 10 m/s is the drop model's own artefact and wrecks nothing else.
inline constexpr double kDivergedSpeed = 20.0;

struct World {
  struct GeomInfo {
    enum class Kind { robot, object, table };
    Kind kind = Kind::robot;
    int object = -1;   ///< index into objects
    int pad = -1;      ///< tactile pad index
    bool hand = false; ///< palm, finger or pad
    double friction = kRobotFriction;
  };
  struct Object {
    std::string name, cls;
    dBodyID body = nullptr;  ///< nullptr: static (the table)
    std::vector<dGeomID> geoms;
    ObjectModel model;       ///< its class's properties and the scene's overrides (a cut piece: its own)
    bool removed = false;
    SceneObject spec;             ///< as the scene declared it (a cut piece: with its own shape and mass)
    double cut_depth = 0.0;       ///< how far a blade has sunk into it, m
    bool just_cut = false;        ///< cut and still under the blade: no new cut until it leaves
    double saw_force = 0.0;       ///< the blade's normal force on it, low-pass filtered, N
    Eigen::Vector3d saw_velocity = Eigen::Vector3d::Zero();  ///< the blade's speed over it, filtered
    std::string root;             ///< the scene object it was cut from (itself if never cut)
    // A liquid (a class with `particles = N`) is N small bodies: the liquid itself has none, its
    // particles are objects of their own that the world outside the simulation never sees.
    std::vector<int> particles;  ///< for a liquid: its particles
    int liquid = -1;             ///< for a particle: its liquid
    /// A body of its own that is not a liquid's particle: what grips, joints and threads hold.
    bool solid() const { return body && liquid < 0; }
    // Its geometry, read from its model's shape (the one place the rules live: object_shape.hpp).
    const ObjectShape& shape() const { return model.shape; }
    /// Half extents of the shape's body (a handle left out), body frame.
    Eigen::Vector3d half() const { return model.shape.half_extents(); }
    bool is_vessel() const { return model.shape.kind == ObjectShape::Kind::vessel; }
  };
  struct Group {  ///< links joined by fixed joints: one ODE body
    dBodyID body = nullptr;
    int root = 0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< in the root link's frame
  };
  struct Contact {
    dJointFeedback feedback;
    const GeomInfo* a = nullptr;
    const GeomInfo* b = nullptr;
    dBodyID body_a = nullptr, body_b = nullptr;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< pushes a away from b
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// The force on a's side.
    Eigen::Vector3d force_on_a() const { return body_a ? vec(feedback.f1) : -vec(feedback.f2); }
  };

  dWorldID world = nullptr;
  dSpaceID space = nullptr;
  dJointGroupID contact_group = nullptr;
  double time = 0.0;
  std::mt19937 rng;
  double position_noise = 0.0, yaw_noise = 0.0;

  // Robot
  RobotModel model;
  std::vector<Group> groups;
  std::vector<int> link_group;
  std::vector<dJointID> hinge;  ///< per link: a hinge or a slider; nullptr where the joint is fixed
  /// Per link: its joint's value where the hinge was built (ODE reads the angle from there).
  std::vector<double> hinge_reference;
  /// A moving link's joint value: ODE's reading plus the reference.
  double joint_angle(int link) const;
  std::vector<int> arm_links, hand_links, mimic_links;
  std::size_t arm_link_count = 0;  ///< links before the hand's in model.links
  std::unique_ptr<ArmController> controller;
  std::unique_ptr<motion::ForceController> force_control;
  std::deque<GeomInfo> infos;
  std::vector<dGeomID> robot_geoms;
  int palm_group = -1;
  std::vector<int> pad_fingers;
  std::vector<double> hand_effort;
  std::vector<HandJoint> hand_joints;                ///< the hand's commanded joints, as its driver reports them
  std::deque<dJointFeedback> hand_feedback;          ///< per hand joint: the force its drive exerts
  bool tactile = true;                               ///< whether the hand reports its pads' forces (tactile = pads)
  double grasp_force = 0.0;                          ///< a force-controlled hold (grasp_force = …); 0: hold by squeezing past where it stopped
  std::vector<double> hold_force;                    ///< per hand joint: the force (or torque) a force-controlled hold applies now

  // Objects
  std::vector<Object> objects;
  std::map<std::string, int> object_index;

  // Commands
  motion::Pose desired;
  Eigen::Vector3d force_cmd = Eigen::Vector3d::Zero();
  enum class HandMode { position, velocity, hold };
  HandMode hand_mode = HandMode::position;
  std::vector<double> hand_target, hand_speed_cmd;
  std::vector<double> hold_squeeze;  ///< per joint: how far past where it stopped a holding joint pushes
  double hand_speed = 0.5;
  bool closing = false;  ///< the fingers close to grasp (HandDriver::Motion::closing)

  // Sensing, from the last step
  std::vector<Contact> contacts;
  std::vector<double> pad_force;
  Eigen::Vector3d wrist = Eigen::Vector3d::Zero();
  std::map<std::pair<int, int>, bool> touching;
  std::map<int, int> support;
  std::vector<double> q_arm, qd_arm;
  ArmState arm_state;                                ///< in the arm's base frame, as its kinematics are
  motion::Pose tcp;                                  ///< in the world, like everything the drivers give
  Eigen::Vector3d tcp_velocity = Eigen::Vector3d::Zero();
  /// Where the scene placed the robot's base (RobotDecl::placed_at): from the arm's frame to the world.
  Eigen::Isometry3d robot_base = Eigen::Isometry3d::Identity();

  // The grasp attachment
  dJointID attachment = nullptr;
  dJointFeedback attachment_feedback{};
  int attached = -1;
  double slack_time = 0.0, slip_time = 0.0;

  ~World();
  void destroy();

  // ---- robot_builder.cpp
  /// Bodies (one per group of links joined by fixed joints, at its centre of mass), collision
  /// shapes, hinges and sliders built at a reference posture, the controller, and the start posture; throws
  /// std::invalid_argument naming the robot, the model and what is wrong.
  void build_robot(const RobotDecl& robot, const Eigen::Isometry3d& base);
  std::vector<int> finger_roots;  ///< the first link of each finger

  // ---- objects.cpp
  /// An object of the scene, its properties resolved (object_model): its body and geoms, at `at`,
  /// set down on what is below it when `rest`.
  int add_object(const SceneObject& o, ObjectModel model, const Eigen::Vector3d& at, bool rest);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Matrix3d>> pending_offsets_;
  /// Whether an object is a liquid or one of a liquid's drops (its class flows): a pipette draws it.
  bool flows(const Object& o) const;
  /// Whether a point lies inside a vessel's walls, below its rim; `margin` beyond both.
  bool inside(const Object& vessel, const Eigen::Vector3d& point, double margin = 0.0) const;
  /// Whether an object is in a vessel, as vision sees it: its centre (or the lower end of a held
  /// long object without a handle: a knife dipped in to stir) goes in below the rim and counts as out only once 1 cm beyond
  /// it (thesis Table 2.3's touching and leaving thresholds): a spoon that stops just as it dips in
  /// does not flicker in and out.
  bool in_vessel(int vessel, int object) const;
  /// The lowest point of an object's geometry, world frame (a box's lowest corner, a capsule's or
  /// a cylinder's lowest end, a sphere's bottom).
  Eigen::Vector3d lowest_point(const Object& object) const;
  mutable std::set<std::pair<int, int>> in_vessel_;  ///< (vessel, object) pairs vision last saw inside
  /// The gap between two objects' surfaces, or 0 when they touch (or one is in the other, a
  /// vessel): the gap between their bounding boxes, and where those are near, the nearest of their
  /// shapes' gaps (a long spoon held tilted over a cup has a bounding box far bigger than itself).
  double distance(int i, int j) const;
  /// The height an object set down at (x, y) rests at: the highest top below its footprint, or a
  /// vessel's inner bottom when it fits through the opening.
  double rest_height(const Object& ob, const Eigen::Vector3d& at) const;
  /// Whether an object set down at (x, y) would stand on the table alone, clear of the others.
  bool free_on_table(const Object& ob, const Eigen::Vector3d& at, int self) const;
  std::pair<Eigen::Vector3d, Eigen::Vector3d> aabb(const Object& ob) const;
  const Object* find(const std::string& name) const;
  /// What an object rests on: the object that holds it up hardest (from the contacts); for a
  /// liquid, what most of its particles are in or rest on.
  std::optional<std::string> support_of(const std::string& object) const;

  // ---- pipettes.cpp
  /// A held pipette draws in the liquid its tip is in: each drop (or one-body sample) of a liquid
  /// whose centre is within its own radius and 5 mm of the tip, and that fits through the bore,
  /// goes into the tube, stacked up from the tip, and is joined to it until the tube is full. The
  /// bulb is not simulated; its suction is (docs/simulation.md, "Pipettes").
  void draw_liquids();
  struct Drawn {
    int object = -1, pipette = -1;
    dJointID joint = nullptr;
  };
  std::vector<Drawn> drawn;

  // ---- liquids.cpp
  /// A liquid: its class's `particles` bodies of its shape, the mass split among them, poured in at
  /// (x, y): layer on layer on what is there, inside a vessel whose opening is there.
  void add_liquid(const SceneObject& o, ObjectModel model, const Eigen::Vector3d& at);
  /// Where a liquid is, seen from an object: its middle particle's distance (half of it is nearer).
  double liquid_distance(const Object& liquid, int other) const;
  /// The box around a liquid's particles.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> liquid_box(const Object& liquid) const;

  // ---- control.cpp
  void read_arm();
  std::vector<double> hand_positions() const;
  void drive_hand();
  /// One 1 ms step: the control laws, collisions, the physics, then sensing, cutting and the grasp.
  void step_once();
  /// Whether this step's contacts have the hand on an object it does not hold (pressing, pushing,
  /// closing on it): the steps the solver sweeps kPressingSolverSweeps times.
  bool hand_touches_loose_object() const;

  // ---- divergence.cpp
  /// Set, once, when a body moved faster than kDivergedSpeed or left the numbers: the sentence that
  /// says when and which. The world steps on, but what it does is no longer physics.
  std::optional<std::string> divergence;
  void watch_divergence();

  // ---- contacts.cpp
  static void near_callback(void* data, dGeomID a, dGeomID b) { static_cast<World*>(data)->collide(a, b); }
  void collide(dGeomID ga, dGeomID gb);
  void sense();

  // ---- grasp.cpp
  void update_attachment();
  void detach();

  // ---- cutting.cpp (thesis 2.4.2, Table B.9)
  /// A held knife pressed on a cuttable object and drawn across it sinks in by
  /// F·|v_t|·dt / (cut_resistance · thickness) a step (F the blade's normal force, v_t the
  /// blade's speed over the object's surface); once through, the object is in two.
  void cut();
  /// Cuts a capsule in two across its axis under the held blade: the larger piece keeps the
  /// name, the other is NAME.1 (NAME.2, … as cutting goes on).
  void split(int index);
  std::map<std::string, int> pieces;  ///< pieces cut off each object so far
  const ClassLibrary* classes = nullptr;

  // ---- bonds.cpp (break_off, pick_apart)
  /// A part (a class with `break_force`) and one object it touched when the scene started, held
  /// together by a fixed joint until the force or the torque about the face where they meet,
  /// low-pass filtered, passes the part's thresholds.
  struct Bond {
    int part = -1, whole = -1;
    dJointID joint = nullptr;  ///< nullptr once broken
    dJointFeedback feedback{};
    Eigen::Vector3d face = Eigen::Vector3d::Zero();  ///< where the part meets the whole, part frame
    double break_force = 0.0, break_torque = 0.0;     ///< N, N m
    double force = 0.0, torque = 0.0;                 ///< the load now, filtered
  };
  std::deque<Bond> bonds;  ///< only ever appended to: the joints hold pointers to their feedback
  /// Joins every part to what it touches (not the table); throws std::invalid_argument naming a
  /// part that touches nothing.
  void join_parts();
  /// Breaks the joints whose load passed their thresholds this step.
  void break_bonds();

  // ---- threads.cpp (screw, unscrew)
  /// A lid (a class with `thread_pitch` and `thread_turns`) and, while screwed on, the vessel it
  /// is screwed onto: a piston joint along the vessel's axis whose slide the turn drives.
  struct Thread {
    int lid = -1, vessel = -1;
    dJointID joint = nullptr;  ///< nullptr: not on a thread
    double pitch = 0.0, turns = 0.0;  ///< m a turn; turns from seated to free
    double turned = 0.0;       ///< rad turned out from seated
    double seat = 0.0;         ///< the piston's position when seated
    /// How far it turns from seated to free, rad.
    double free_at() const { return 2 * M_PI * turns; }
    /// The piston's position the thread puts it at, turned as it is.
    double height() const { return seat + pitch * turned / (2 * M_PI); }
  };
  std::vector<Thread> threads;
  /// Lids resting centred on a vessel's rim when the scene starts are screwed on tight (a thread
  /// half declared is refused by object_model, when the object is added).
  void screw_lids_on();
  /// Sets the threads' motors for this step: the slide follows the turn, the turn has friction.
  void drive_threads();
  /// After the step: how far each lid has turned; frees a lid turned out and lifted, and sets a
  /// free one that sits centred on a rim on that vessel's thread's start.
  void turn_threads();
  bool catches_thread(const Thread& t, int vessel) const;
  /// Puts the lid on the thread of the vessel it sits centred on, turned out by `turned`;
  /// whether there was one.
  bool sit_on_thread(Thread& t, double turned);
  void engage_thread(Thread& t, int vessel, double turned);

  // ---- drivers.cpp, vision.cpp
  std::unique_ptr<ArmDriver> arm_driver;
  std::unique_ptr<HandDriver> hand_driver;
  std::unique_ptr<Perception> vision;
};

/// The drivers and the camera of a world (drivers.cpp, vision.cpp).
std::unique_ptr<ArmDriver> make_arm(World& w);
std::unique_ptr<HandDriver> make_hand(World& w);
std::unique_ptr<Perception> make_vision(World& w);

}  // namespace lam::sim
