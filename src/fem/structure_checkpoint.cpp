#include "fem/structure_checkpoint.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace seiche::fem {

namespace {

std::vector<double> to_vector(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

Eigen::VectorXd to_eigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Nodal rotations as 9 values per node (column-major), and back.
std::vector<double> flatten(const std::vector<Mat3>& rotations) {
  std::vector<double> flat;
  flat.reserve(9 * rotations.size());
  for (const Mat3& R : rotations) flat.insert(flat.end(), R.data(), R.data() + 9);
  return flat;
}

std::vector<Mat3> read_rotations(const io::CheckpointReader& r, const std::string& name) {
  const std::vector<double> flat = r.doubles(name);
  if (flat.size() % 9 != 0) {
    throw core::InputError(r.path().string() + ": " + name +
                           " is not 9 values per node (damaged?)");
  }
  std::vector<Mat3> rotations(flat.size() / 9);
  for (std::size_t n = 0; n < rotations.size(); ++n) {
    rotations[n] = Eigen::Map<const Mat3>(flat.data() + 9 * n);
  }
  return rotations;
}

std::int64_t solver_code(LinearSolver::Type t) {
  return t == LinearSolver::Type::umfpack ? 1 : 0;
}

LinearSolver::Type read_solver_code(const io::CheckpointReader& r, const std::string& name) {
  const std::int64_t code = r.integer(name);
  if (code != 0 && code != 1) {
    throw core::InputError(r.path().string() + ": unknown tangent solver (damaged?)");
  }
  return code == 1 ? LinearSolver::Type::umfpack : LinearSolver::Type::cholmod;
}

void write_response(io::CheckpointWriter& w, const std::string& g,
                    const StructureResponse::Snapshot& s) {
  w.write(g + "history", s.history);
  w.write(g + "rotations", flatten(s.rotations));
}

StructureResponse::Snapshot read_response(const io::CheckpointReader& r, const std::string& g) {
  return {.history = r.doubles(g + "history"), .rotations = read_rotations(r, g + "rotations")};
}

}  // namespace

void write_dynamic(io::CheckpointWriter& w, const std::string& group, const DynamicCheckpoint& c) {
  w.write(group + "u", to_vector(c.state.u));
  w.write(group + "v", to_vector(c.state.v));
  w.write(group + "a", to_vector(c.state.a));
  w.write(group + "f", to_vector(c.state.f));
  w.write(group + "time", c.state.t);
  w.write(group + "step", static_cast<std::int64_t>(c.step));
  w.write(group + "substep", std::vector<std::int64_t>{c.substep_level, c.substep_phase});
}

DynamicCheckpoint read_dynamic(const io::CheckpointReader& r, const std::string& group) {
  if (!r.has(group + "u")) {
    throw core::InputError(r.path().string() +
                           " holds no structure state: it was written by another kind of run");
  }
  DynamicCheckpoint c;
  c.state.u = to_eigen(r.doubles(group + "u"));
  c.state.v = to_eigen(r.doubles(group + "v"));
  c.state.a = to_eigen(r.doubles(group + "a"));
  c.state.f = to_eigen(r.doubles(group + "f"));
  c.state.t = r.real(group + "time");
  c.step = static_cast<long>(r.integer(group + "step"));
  if (r.has(group + "substep")) {  // absent from checkpoints written before sub-steps existed
    const std::vector<std::int64_t> sub = r.int64s(group + "substep");
    if (sub.size() != 2) {
      throw core::InputError(r.path().string() + ": " + group +
                             "substep is not a sub-step state of this seiche");
    }
    c.substep_level = static_cast<int>(sub[0]);
    c.substep_phase = static_cast<long>(sub[1]);
  }
  return c;
}

void write_nonlinear_transient(io::CheckpointWriter& w, const std::string& group,
                               const NonlinearTransientCheckpoint& c) {
  const std::string g = group + "nonlinear/";
  w.write(g + "f_int", to_vector(c.solver.f_int));
  w.write(g + "internal_work", c.solver.internal_work);
  w.write(g + "external_work", c.solver.external_work);
  w.write(g + "steps", static_cast<std::int64_t>(c.solver.steps));
  w.write(g + "tangent_solver", solver_code(c.solver.tangent_solver));
  write_response(w, g, c.response);
}

NonlinearTransientCheckpoint read_nonlinear_transient(const io::CheckpointReader& r,
                                                      const std::string& group) {
  const std::string g = group + "nonlinear/";
  if (!r.has(g + "f_int")) {
    throw core::InputError(
        "the checkpoint holds no material history (written by a linear transient run): "
        "restart with the case it was written with");
  }
  NonlinearTransientCheckpoint c;
  c.solver.f_int = to_eigen(r.doubles(g + "f_int"));
  c.solver.internal_work = r.real(g + "internal_work");
  c.solver.external_work = r.real(g + "external_work");
  c.solver.steps = static_cast<long>(r.integer(g + "steps"));
  c.solver.tangent_solver = read_solver_code(r, g + "tangent_solver");
  c.response = read_response(r, g);
  return c;
}

void write_static_path(io::CheckpointWriter& w, const std::string& group,
                       const StaticPathCheckpoint& c) {
  const std::string g = group + "static/";
  w.write(g + "time", c.state.time);
  w.write(g + "load_factor", c.state.load_factor);
  w.write(g + "step", static_cast<std::int64_t>(c.state.step));
  w.write(g + "nominal", c.state.nominal);
  w.write(g + "size", c.state.size);
  w.write(g + "previous", to_vector(c.state.previous));
  w.write(g + "tangent_solver", solver_code(c.state.tangent_solver));
  w.write(g + "reactions", to_vector(c.reactions));
  write_response(w, g, c.response);
}

StaticPathCheckpoint read_static_path(const io::CheckpointReader& r, const std::string& group,
                                      const Eigen::VectorXd& u) {
  const std::string g = group + "static/";
  if (!r.has(g + "load_factor")) {
    throw core::InputError(
        "the checkpoint holds no nonlinear static path (written by a transient run): restart "
        "with the case it was written with");
  }
  StaticPathCheckpoint c;
  c.state.u = u;
  c.state.time = r.real(g + "time");
  c.state.load_factor = r.real(g + "load_factor");
  c.state.step = static_cast<long>(r.integer(g + "step"));
  c.state.nominal = r.real(g + "nominal");
  c.state.size = r.real(g + "size");
  c.state.previous = to_eigen(r.doubles(g + "previous"));
  c.state.tangent_solver = read_solver_code(r, g + "tangent_solver");
  c.reactions = to_eigen(r.doubles(g + "reactions"));
  c.response = read_response(r, g);
  return c;
}

void write_output_record(io::CheckpointWriter& w, const std::string& group,
                         const run::OutputRecord& record) {
  record.write(w, group + "outputs/");
}

run::OutputRecord read_output_record(const io::CheckpointReader& r, const std::string& group) {
  if (!r.has(group + "outputs/frame_times")) {
    throw core::InputError(r.path().string() + " has no record of the structure's outputs (" +
                           group +
                           "outputs/): it was written by an older seiche, which kept one record "
                           "for the whole run; continue it with that seiche, or start a new run");
  }
  return run::OutputRecord::read(r, group + "outputs/");
}

void check_fits(const DofMap& dofs, const DynamicState& s) {
  const auto n = static_cast<Eigen::Index>(dofs.total);
  if (s.u.size() != n || s.v.size() != n || s.a.size() != n) {
    throw core::InputError(fmt::format(
        "the checkpoint does not fit this case: {} structural DOFs where the case has {}; "
        "restart with the case the checkpoint was written with",
        s.u.size(), n));
  }
}

}  // namespace seiche::fem
