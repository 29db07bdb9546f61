#pragma once
// What vision reports (thesis 2.1.2.1–2.1.2.2): object positions (centre of mass), a yaw for
// elongated objects from their major axis, how far apart two objects' surfaces are, from which
// touching relations follow (Figure 2.4), and what an object rests on.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lam/core/plugin.hpp"

namespace lam {

struct PerceivedObject {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< centre of mass, world frame
  std::optional<double> yaw;                            ///< elongated objects only, radians
  double top = 0.0;                                     ///< height of the object's top face
  std::optional<double> bottom;                         ///< height of its lowest point (else as far below as top is above)
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();     ///< half sizes of its axis-aligned bounding box
  std::optional<Eigen::Vector3d> handle;                ///< the middle of its handle, if it has one
  /// An open vessel's inner floor: its height, and the half width of the opening above it.
  std::optional<double> floor;
  double opening = 0.0;
};

class BOOST_SYMBOL_VISIBLE Perception : public Component {
 public:
  /// A new picture of the scene.
  virtual std::vector<PerceivedObject> perceive() = 0;
  /// The distance between the surfaces of two objects in the last picture (0 when touching).
  virtual double surface_distance(const std::string& a, const std::string& b) const = 0;
  /// What an object is seen resting on (or in), if anything: how support roles left unbound are
  /// inferred.
  virtual std::optional<std::string> support_of(const std::string& object) const = 0;
};

}  // namespace lam
