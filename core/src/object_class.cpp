#include "lam/core/object_class.hpp"

#include <stdexcept>

namespace lam {

namespace {
ParamSpec spec(std::string name, ParamKind kind, Dimension d, std::string doc, std::size_t size = 3) {
  ParamSpec p = make_param(std::move(name), kind, d, std::move(doc));
  p.size = size;
  return p;
}
ParamSpec req(std::string name, ParamKind kind, Dimension d, std::string doc) {
  ParamSpec p = spec(std::move(name), kind, d, std::move(doc));
  p.required = true;
  return p;
}
}  // namespace

std::span<const PrimitiveSignature> shape_signatures() {
  using K = ParamKind;
  using D = Dimension;
  static const std::vector<PrimitiveSignature> kShapes = {
      {"box", "a cuboid centred on the object's origin",
       {req("size", K::vector, D::length, "edge lengths along x, y, z"),
        spec("handle", K::vector, D::length,
             "a handle of these edge lengths sticking out of the -x end, its bottom 2 mm over the box's "
             "(a cutting board's)")}},
      {"sphere", "a ball", {req("radius", K::quantity, D::length, "radius")}},
      {"cylinder", "a cylinder with its axis along the object's z",
       {req("radius", K::quantity, D::length, "radius"), req("length", K::quantity, D::length, "length along the axis")}},
      {"capsule", "a cylinder with hemispherical ends, axis along the object's x (elongated objects)",
       {req("radius", K::quantity, D::length, "radius"),
        req("length", K::quantity, D::length, "length of the cylindrical part")}},
      {"vessel", "an open container (cup, bowl, bucket, bottle body) with its opening up",
       {req("radius", K::quantity, D::length, "outer radius"), req("height", K::quantity, D::length, "outer height"),
        req("wall", K::quantity, D::length, "wall and bottom thickness"),
        spec("handle", K::vector, D::length,
             "a handle of these edge lengths sticking out of the -x side, its top flush with the rim "
             "(a scoop's, a saucepan's)")}},
  };
  return kShapes;
}

std::span<const ParamSpec> object_property_specs() {
  using K = ParamKind;
  using D = Dimension;
  static const std::vector<ParamSpec> kProps = [] {
    std::vector<ParamSpec> p;
    ParamSpec shape = spec("shape", K::call, D::none, "box(…), sphere(…), cylinder(…), capsule(…) or vessel(…)");
    for (const auto& s : shape_signatures()) shape.choices.push_back(s.name);
    p.push_back(shape);
    p.push_back(spec("mass", K::quantity, D::mass, "mass"));
    p.push_back(spec("friction", K::quantity, D::none, "Coulomb friction coefficient"));
    p.push_back(spec("grasp", K::symbol, D::none, "the preshape used to grasp it (power, precision, …)"));
    p.push_back(spec("color", K::text, D::none, "colour for plots, e.g. \"red\" or \"#c0392b\""));
    p.push_back(spec("cut_resistance", K::quantity, D::stiffness,
                     "the blade force needed per metre of thickness under the blade; absent: not cuttable"));
    p.push_back(spec("break_force", K::quantity, D::force,
                     "a part: joined to what it touches when the scene starts (not the table) until the force "
                     "on the joint passes this (break_off, pick_apart); absent: a free object"));
    p.push_back(spec("break_torque", K::quantity, D::torque,
                     "a part: the torque about the face it is joined at that breaks it; absent: break_force "
                     "times the distance from the part's centre to that face"));
    p.push_back(spec("thread_pitch", K::quantity, D::length,
                     "a lid: how far one turn screws it on (with thread_turns); a lid centred on a vessel's rim "
                     "when the scene starts is screwed on"));
    p.push_back(spec("thread_turns", K::quantity, D::none, "a lid: the turns from screwed on tight to free"));
    p.push_back(spec("capacity", K::quantity, D::mass, "the load a container or board can carry"));
    p.push_back(spec("frame", K::call, D::none,
                     "a frame of the object that primitives may aim at: NAME(at = (x, y, z)), in its own "
                     "axes from its centre (where a hand takes a knife, say)"));
    p.push_back(spec("particles", K::quantity, D::none,
                     "a liquid or grain: this many bodies of the (sphere) shape sharing the mass, in the "
                     "simulation; one body on the kinematic backend"));
    return p;
  }();
  return kProps;
}

void ClassLibrary::add(ObjectClass cls) {
  if (classes_.count(cls.name)) throw std::invalid_argument("class '" + cls.name + "' is defined twice");
  std::string name = cls.name;
  classes_.emplace(std::move(name), std::move(cls));
}

const ObjectClass* ClassLibrary::find(std::string_view name) const {
  auto it = classes_.find(name);
  return it == classes_.end() ? nullptr : &it->second;
}

std::vector<std::string> ClassLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& [name, c] : classes_) out.push_back(name);
  return out;
}

const Value* ClassLibrary::property(std::string_view cls, std::string_view property) const {
  // The depth bound keeps a (reported) inheritance cycle from looping.
  const ObjectClass* c = find(cls);
  for (std::size_t depth = 0; c && depth <= classes_.size(); ++depth) {
    auto it = c->properties.find(std::string(property));
    if (it != c->properties.end()) return &it->second;
    c = c->parent.empty() ? nullptr : find(c->parent);
  }
  return nullptr;
}

bool ClassLibrary::is_a(std::string_view cls, std::string_view ancestor) const {
  const ObjectClass* c = find(cls);
  for (std::size_t depth = 0; c && depth <= classes_.size(); ++depth) {
    if (c->name == ancestor) return true;
    c = c->parent.empty() ? nullptr : find(c->parent);
  }
  return false;
}

}  // namespace lam
