// The MJCF a plant simulates, written from the values it set in its compiled model.
//
// A plant compiles its base MJCF (the file in models/, with the workpiece pasted in), writes
// the scenario's parameters into the compiled mjModel (masses, friction, stiffness, contact
// parameters, timestep, integrator) and calls mj_setConst. WriteBackMjcf() then writes every
// value that differs from the base compile back into the base text at full precision (%.17g,
// which MuJoCo's parser reads back as the same double), and the plant recompiles that text:
// FirstModelDifference() must find the recompiled model equal to the edited one bit for bit in
// every array, option and statistic, so the text is exactly the model as simulated.
//
// What is written back, and how:
// - opt.timestep, opt.integrator: <option timestep integrator>;
// - a body's mass, inertia or inertial frame: an <inertial pos quat mass diaginertia> element
//   in the body, with <compiler inertiafromgeom="auto"> so that it counts (bodies without one
//   keep the inertia of their geoms); its quat is the simulated principal frame moved by a few
//   ulps where needed, so that the compiler's normalisation gives that frame bit for bit; the
//   body's geoms' explicit mass attributes are scaled by the same factor as the body, for the
//   reader (with an <inertial> MuJoCo ignores them);
// - a joint's stiffness, damping, frictionloss, armature: attributes of the <joint>;
// - a contact pair's solref, solimp, friction, margin, gap: attributes of the <pair>.
// The values mj_setConst derives (subtree masses, inverse weights, the statistic whose mean
// inertia scales the solver's tolerance) the compiler derives again, and the check covers them.
// Anything else that differs makes the check fail, naming the field (the plant changed
// something this file does not know how to write): MujocoPlant::FinishModel throws
// std::logic_error.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace fb {

// Minimal editing of MJCF text: elements are found by tag and name attribute (MJCF names are
// unique per element type) outside comments; attribute values are double-quoted.
class MjcfText {
 public:
  explicit MjcfText(std::string xml) : xml_(std::move(xml)) {}

  // The value of attr in <tag name="name"> (the first <tag> when name is empty), or "" when
  // the element has no such attribute. Throws std::logic_error when the element is missing.
  std::string Attribute(const std::string& tag, const std::string& name,
                        const std::string& attr) const;
  // Sets (replaces or adds) attr="value" in that element's start tag.
  void SetAttribute(const std::string& tag, const std::string& name, const std::string& attr,
                    const std::string& value);
  // Adds child (one element, no indentation) as the first child of that element.
  void InsertChild(const std::string& tag, const std::string& name, const std::string& child);
  // Adds text right after the root <mujoco ...> start tag.
  void InsertAfterRoot(const std::string& text);
  // Whether an element <tag> exists.
  bool Has(const std::string& tag) const;

  const std::string& str() const { return xml_; }

 private:
  struct Tag {
    std::size_t begin = 0, end = 0;  // '<' and one past '>'
  };
  bool Find(const std::string& tag, const std::string& name, Tag* t) const;
  Tag Require(const std::string& tag, const std::string& name) const;

  std::string xml_;
};

// base_xml with the values in which m differs from base (compiled from base_xml) written in.
std::string WriteBackMjcf(const std::string& base_xml, const mjModel* base, const mjModel* m);

// The first difference between two compiled models, bit for bit, over the sizes, every array,
// the options and the statistic, e.g. "body_mass[3]: 0.05 vs 0.5"; "" when they are equal.
std::string FirstModelDifference(const mjModel* a, const mjModel* b);

}  // namespace fb
