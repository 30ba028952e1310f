#include "postproc/particle_view.hpp"

namespace scree::postproc {

namespace {

// The raw values of a field, checked for type and components; nullptr when absent and optional.
template <class T>
const T* field_values(const io::Frame& frame, const std::string& name, std::uint32_t components,
                      bool required, const std::string& source) {
  if (!frame.has_field(name)) {
    if (required) throw io::FrameError("frame file '" + source + "' has no '" + name + "' field");
    return nullptr;
  }
  const io::FrameField& field = frame.field(name);
  if (field.type != io::field_type_of<T>() || field.components != components) {
    throw io::FrameError("frame file '" + source + "': field '" + name + "' is " +
                         io::field_type_name(field.type) + " x" + std::to_string(field.components) +
                         ", expected " + io::field_type_name(io::field_type_of<T>()) + " x" +
                         std::to_string(components));
  }
  if (field.bytes.size() != frame.particle_count * components * sizeof(T)) {
    throw io::FrameError("frame file '" + source + "': field '" + name + "' has the wrong size");
  }
  return reinterpret_cast<const T*>(field.bytes.data());
}

}  // namespace

ParticleView make_particle_view(const io::Frame& frame, const std::string& source) {
  ParticleView view;
  view.count = frame.particle_count;
  view.position = field_values<double>(frame, "position", 3, true, source);
  view.kind = field_values<std::uint32_t>(frame, "kind", 1, true, source);
  view.velocity = field_values<float>(frame, "velocity", 3, false, source);
  view.density = field_values<float>(frame, "density", 1, false, source);
  view.pressure = field_values<float>(frame, "pressure", 1, false, source);
  view.id = field_values<std::uint32_t>(frame, "id", 1, false, source);
  return view;
}

}  // namespace scree::postproc
