#include "solver/app/state_frames.hpp"

namespace scree {

namespace {

template <class T>
std::vector<T> flatten(const std::vector<Vector3<T>>& vectors) {
  std::vector<T> flat(vectors.size() * 3);
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    flat[3 * i] = vectors[i].x;
    flat[3 * i + 1] = vectors[i].y;
    flat[3 * i + 2] = vectors[i].z;
  }
  return flat;
}

template <class T>
std::vector<Vector3<T>> unflatten(const std::vector<T>& flat) {
  std::vector<Vector3<T>> vectors(flat.size() / 3);
  for (std::size_t i = 0; i < vectors.size(); ++i)
    vectors[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return vectors;
}

}  // namespace

io::Frame frame_from_state(const ParticleState& state, const SolverSettings& settings) {
  io::Frame frame;
  frame.particle_count = state.size();
  frame.dimensions = static_cast<std::uint32_t>(settings.dimensions);
  frame.add_field("id", 1, state.id);
  frame.add_field("kind", 1, state.kind);
  frame.add_field("position", 3, flatten(state.position));
  frame.add_field("velocity", 3, flatten(state.velocity));
  frame.add_field("density", 1, state.density);
  std::vector<float> pressure(state.size());
  for (std::size_t i = 0; i < state.size(); ++i)
    pressure[i] = settings.model.equation_of_state.pressure(state.density[i]);
  frame.add_field("pressure", 1, pressure);
  if (!state.previous_velocity.empty()) {
    frame.add_field("previous_velocity", 3, flatten(state.previous_velocity));
    frame.add_field("previous_density", 1, state.previous_density);
  }
  return frame;
}

ParticleState state_from_frame(const io::Frame& frame) {
  ParticleState state;
  state.id = frame.get_field<std::uint32_t>("id", 1);
  state.kind = frame.get_field<std::uint32_t>("kind", 1);
  state.position = unflatten(frame.get_field<double>("position", 3));
  state.velocity = unflatten(frame.get_field<float>("velocity", 3));
  state.density = frame.get_field<float>("density", 1);
  if (frame.has_field("previous_velocity")) {
    state.previous_velocity = unflatten(frame.get_field<float>("previous_velocity", 3));
    state.previous_density = frame.get_field<float>("previous_density", 1);
  }
  return state;
}

}  // namespace scree
