// Running ccx for the dry modes and taking its results back to the deck's nodes (calculix.hpp).
#include "seaload/structure/calculix.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "structure/calculix_files.hpp"

extern char** environ;

namespace seaload {

namespace fs = std::filesystem;
using detail::DeckLine;

namespace {

fs::path find_ccx() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ccx";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  throw InputError("CalculiX's solver 'ccx' is not on PATH: install Debian's package calculix-ccx (bash scripts/setup.sh does)");
}

// Runs `ccx -i deck` in `folder`, its output into ccx.log; the exit status.
int run_ccx(const fs::path& folder) {
  const fs::path ccx = find_ccx();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  posix_spawn_file_actions_addopen(&actions, 1, "ccx.log", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::string program = ccx.string(), flag = "-i", job = "deck";
  char* argv[] = {program.data(), flag.data(), job.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw Error("could not start " + program + ": " + std::strerror(spawned));
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw Error("waiting for ccx failed");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// ccx's *ERROR messages from its log, each with the deck's line when ccx quotes a card image.
std::string ccx_errors(const fs::path& log, const std::vector<DeckLine>& deck) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find("*ERROR") == std::string::npos || lines[i].find("at least one fatal") != std::string::npos) continue;
    std::string message = lines[i].substr(lines[i].find("*ERROR"));
    size_t j = i + 1;
    for (; j < lines.size() && !lines[j].empty() && lines[j].find("*ERROR") == std::string::npos && lines[j].rfind(" STEP", 0) != 0; ++j)
      message += " " + lines[j].substr(lines[j].find_first_not_of(' ') == std::string::npos ? 0 : lines[j].find_first_not_of(' '));
    if (message.find("Card image:") != std::string::npos && i + 1 < lines.size())
      if (const DeckLine* card = detail::find_card(deck, lines[i + 1])) message = card->origin.str() + ": " + message;
    out += (out.empty() ? "" : "\n") + message;
    i = j - 1;
  }
  return out;
}

Mat3 cross_matrix(const Vec3& r) {
  Mat3 m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

// Which of an element's deck nodes each of its result nodes was expanded from: for a beam, the node
// nearest along the axis; for a shell, the node nearest in the element's plane.
std::map<int, size_t> expanded_from(const StructuralElement& e, const std::vector<int>& result_nodes, const detail::FrdResults& frd,
                                    const std::vector<Vec3>& x) {
  std::map<int, size_t> owner;
  const Vec3 a = x[e.nodes.front()];
  Vec3 axis = Vec3::Zero(), normal = Vec3::Zero();
  if (e.kind == StructuralElementKind::beam) {
    for (size_t n : e.nodes) axis = (x[n] - a).norm() > axis.norm() ? Vec3(x[n] - a) : axis;
    axis.normalize();
  } else {
    const size_t corners = e.nodes.size() == 3 || e.nodes.size() == 6 ? 3 : 4;
    for (size_t k = 0; k < corners; ++k) normal += x[e.nodes[k]].cross(x[e.nodes[(k + 1) % corners]]);  // Newell
    normal.normalize();
  }
  for (int q : result_nodes) {
    const Vec3& p = frd.node.at(q);
    Real best = std::numeric_limits<Real>::infinity();
    for (size_t n : e.nodes) {
      const Vec3 d = p - x[n];
      const Real distance = e.kind == StructuralElementKind::beam ? std::abs(d.dot(axis)) : (d - d.dot(normal) * normal).norm();
      if (distance < best) best = distance, owner[q] = n;
    }
  }
  return owner;
}

// The modes at the deck's nodes from ccx's result nodes (see the header).
void modes_at_deck_nodes(DryModes& out, const detail::FrdResults& frd) {
  const size_t N = out.node_position.size();
  std::vector<std::set<int>> sources(N);
  std::vector<bool> expanded_node(N, false);  // of a beam or shell: its bricks' rigid motion
  std::map<int, size_t> result_index;
  for (const auto& [q, x] : frd.node) result_index.emplace(q, result_index.size());
  for (StructuralElement& e : out.elements) {
    if (e.kind == StructuralElementKind::beam || e.kind == StructuralElementKind::shell) {
      const auto expanded = frd.element.find(e.id);
      if (expanded == frd.element.end()) continue;
      e.result_nodes.assign(e.nodes.size(), {});
      for (const auto& [q, n] : expanded_from(e, expanded->second, frd, out.node_position)) {
        sources[n].insert(q);
        const size_t k = static_cast<size_t>(std::find(e.nodes.begin(), e.nodes.end(), n) - e.nodes.begin());
        e.result_nodes[k].push_back(result_index.at(q));
      }
      for (size_t n : e.nodes) expanded_node[n] = true;
    }
  }
  for (size_t n = 0; n < N; ++n) {
    const auto own = frd.node.find(out.node_id[n]);
    if (sources[n].empty() && own != frd.node.end() && (own->second - out.node_position[n]).norm() <= 1e-9 * (1 + out.node_position[n].norm()))
      sources[n].insert(out.node_id[n]);
  }
  for (size_t m = 0; m < out.modes.size(); ++m) {
    DryMode& mode = out.modes[m];
    mode.translation.assign(N, Vec3::Zero());
    mode.rotation.assign(N, Vec3::Zero());
    const std::map<int, Vec3>& u = frd.displacement[m];
    for (size_t n = 0; n < N; ++n) {
      if (sources[n].empty()) continue;
      if (!expanded_node[n]) {
        for (int q : sources[n]) mode.translation[n] += u.at(q);
        mode.translation[n] /= static_cast<Real>(sources[n].size());
        continue;
      }
      // The cross-section's rigid motion: least squares of u_q = u + theta x r_q, r_q = x_q - x_n
      // (a shell's bricks lie along its normal: the rotation about the normal is left zero, the
      // minimum-norm solution).
      Eigen::MatrixXd a(3 * sources[n].size(), 6);
      Eigen::VectorXd b(3 * sources[n].size());
      long row = 0;
      for (int q : sources[n]) {
        a.block<3, 3>(row, 0) = Mat3::Identity();
        a.block<3, 3>(row, 3) = -cross_matrix(frd.node.at(q) - out.node_position[n]);
        b.segment<3>(row) = u.at(q);
        row += 3;
      }
      const Vec6 fit = a.completeOrthogonalDecomposition().solve(b);
      mode.translation[n] = fit.head<3>();
      mode.rotation[n] = fit.tail<3>();
    }
    mode.stress.assign(frd.node.size(), Vec6::Zero());
    if (m < frd.stress.size()) {
      size_t k = 0;
      for (const auto& [q, x] : frd.node) {
        const auto s = frd.stress[m].find(q);
        if (s != frd.stress[m].end()) mode.stress[k] = s->second;
        ++k;
      }
    }
  }
}

// Rigid-body modes: the six lowest of a free-free structure, their frequencies zero to ccx's
// precision: below 0.05 rad/s (a period of two minutes: no ship structure's distortion mode) and
// below 1e-3 of the highest computed.
void classify(DryModes& out, const ModeRequest& request, const fs::path& deck) {
  const size_t rigid = request.free_free ? 6 : 0;
  if (out.modes.size() <= rigid)
    throw InputError("ccx found " + std::to_string(out.modes.size()) + " modes" + (request.free_free ? ", no distortion mode beyond the six rigid-body ones" : "") +
                         (request.max_frequency_rad_s ? " below " + std::to_string(*request.max_frequency_rad_s) + " rad/s" : std::string()) +
                         ": raise the frequency range or the number of modes",
                     {deck.string()});
  const Real highest = std::abs(out.modes.back().natural_frequency);
  size_t zero = 0;
  for (const DryMode& m : out.modes) zero += std::abs(m.natural_frequency) < std::max(0.05, 1e-3 * highest);
  if (zero < rigid)
    throw InputError("ccx found " + std::to_string(zero) + " rigid-body modes, not six: a free-free model is needed (no *BOUNDARY supports)", {deck.string()});
  if (zero > rigid)
    throw InputError("ccx found " + std::to_string(zero) + " zero-frequency modes where " + std::to_string(rigid) +
                         " are expected: parts of the model are not connected, or it is a mechanism",
                     {deck.string()});
  for (size_t m = 0; m < rigid; ++m) out.modes[m].rigid = true;
}

// The structure's mass from its mass-normalised rigid-body modes Phi (Phi^T M Phi = I): a unit
// translation r = Phi c has the mass r^T M r = c^T c, c fitted to r at the deck's nodes, their
// translations and (beam nodes) rotations. (ccx's own total effective mass counts the rotation
// nodes of its beam and shell knots as translating.)
Real mass_from_rigid_modes(const DryModes& s) {
  const long N = static_cast<long>(s.node_position.size());
  Eigen::MatrixXd phi(6 * N, 6);
  for (long k = 0; k < 6; ++k)
    for (long n = 0; n < N; ++n) {
      const DryMode& mode = s.modes[static_cast<size_t>(k)];
      phi.block<3, 1>(6 * n, k) = mode.translation[static_cast<size_t>(n)];
      phi.block<3, 1>(6 * n + 3, k) = mode.rotation[static_cast<size_t>(n)];
    }
  const auto fit = phi.completeOrthogonalDecomposition();
  Real mass = 0;
  for (long axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(6 * N);
    for (long n = 0; n < N; ++n) r(6 * n + axis) = 1;
    mass += fit.solve(r).squaredNorm() / 3;
  }
  return mass;
}

}  // namespace

// One ccx run of the deck with a *FREQUENCY step and these output requests, in `folder`: its .dat
// and .frd, or InputError with ccx's messages.
std::pair<detail::DatResults, detail::FrdResults> run_frequency_step(const fs::path& deck, const std::vector<DeckLine>& lines, const ModeRequest& request,
                                                                     const fs::path& folder, const std::string& outputs) {
  fs::create_directories(folder);
  write_file_atomically(folder / "deck.inp", [&](std::ostream& o) {
    o << "** " << deck.string() << " with the *FREQUENCY step seaload runs\n";
    for (const DeckLine& l : lines) o << l.text << "\n";
    o << "*STEP\n*FREQUENCY\n" << request.distortion_modes + (request.free_free ? 6 : 0);
    if (request.max_frequency_rad_s) o << ", , " << *request.max_frequency_rad_s / (2 * pi);
    o << "\n" << outputs << "*END STEP\n";
  });
  for (const char* stale : {"deck.dat", "deck.frd"}) fs::remove(folder / stale);
  const int status = run_ccx(folder);
  const std::string errors = ccx_errors(folder / "ccx.log", lines);
  if (status != 0 || !errors.empty())
    throw InputError("ccx failed on the deck (exit status " + std::to_string(status) + ", its log " + (folder / "ccx.log").string() + ")" +
                         (errors.empty() ? std::string() : ":\n" + errors),
                     {deck.string()});
  auto results = std::make_pair(detail::read_dat(folder / "deck.dat"), detail::read_frd(folder / "deck.frd"));
  if (results.second.displacement.size() != results.first.eigenvalue.size())
    throw Error("ccx's results disagree: " + std::to_string(results.first.eigenvalue.size()) + " eigenvalues but " +
                std::to_string(results.second.displacement.size()) + " mode shapes in " + (folder / "deck.frd").string());
  return results;
}

// The beams' section forces (ccx's *EL FILE, SECTION FORCES, which needs 2D output: a second run
// of the same deck in run_folder/section_forces): at each beam node, in the section's axes
// (shear along n1, n2, normal force; moments about n1, n2, the axis). The run's mode shapes are
// checked against the first's (a mode may come back with the opposite sign, which is undone; one
// that comes back another shape keeps none).
void beam_section_forces(DryModes& out, const fs::path& deck, const std::vector<DeckLine>& lines, const ModeRequest& request) {
  std::vector<bool> beam(out.node_id.size(), false);
  for (const StructuralElement& e : out.elements)
    if (e.kind == StructuralElementKind::beam)
      for (size_t n : e.nodes) beam[n] = true;
  if (std::find(beam.begin(), beam.end(), true) == beam.end()) return;
  const fs::path folder = out.run_folder / "section_forces";
  const auto [dat, frd] = run_frequency_step(deck, lines, request, folder, "*NODE FILE, OUTPUT=2D\nU\n*EL FILE, SECTION FORCES\nS\n");
  if (dat.eigenvalue.size() != out.modes.size())
    throw Error("ccx's second run (" + folder.string() + ") found " + std::to_string(dat.eigenvalue.size()) + " modes, the first " +
                std::to_string(out.modes.size()));
  for (size_t m = 0; m < out.modes.size(); ++m) {
    DryMode& mode = out.modes[m];
    if (mode.rigid || m >= frd.stress.size()) continue;
    // The same shape, or its opposite, at the beam nodes, to within 1e-3 of the mode's largest
    // displacement; a mode that came back otherwise keeps no section forces (a cut through a beam
    // then asks for its modal_loads).
    Real same = 0, opposite = 0, size = 0;
    for (const Vec3& u : mode.translation) size = std::max(size, u.norm());
    for (size_t n = 0; n < beam.size(); ++n) {
      if (!beam[n]) continue;
      const auto u = frd.displacement[m].find(out.node_id[n]);
      if (u == frd.displacement[m].end()) continue;
      same = std::max(same, (u->second - mode.translation[n]).norm());
      opposite = std::max(opposite, (u->second + mode.translation[n]).norm());
    }
    const Real sign = same <= opposite ? 1.0 : -1.0;
    if (!(std::min(same, opposite) <= 1e-3 * size)) continue;
    mode.beam_section.assign(out.node_id.size(), Vec6::Zero());
    for (size_t n = 0; n < beam.size(); ++n) {
      const auto f = beam[n] ? frd.stress[m].find(out.node_id[n]) : frd.stress[m].end();
      if (f != frd.stress[m].end()) mode.beam_section[n] = sign * f->second;
    }
  }
}

DryModes run_calculix_modes(const fs::path& deck, const ModeRequest& request, const fs::path& run_folder) {
  if (request.distortion_modes < 1) throw InputError("the number of distortion modes must be at least 1");
  const std::vector<DeckLine> lines = detail::expand_deck(deck);
  const detail::DeckModel model = detail::read_deck_model(lines);
  if (model.node_id.empty()) throw InputError("the deck defines no nodes (*NODE)", {deck.string()});
  const auto [dat, frd] = run_frequency_step(deck, lines, request, run_folder, "*NODE FILE\nU\n*EL FILE\nS\n");
  DryModes out;
  out.node_id = model.node_id;
  out.node_position = model.node_position;
  out.elements = model.elements;
  out.total_mass = dat.total_mass;
  out.run_folder = run_folder;
  for (const auto& [q, x] : frd.node) out.result_position.push_back(x);
  for (Real lambda : dat.eigenvalue) out.modes.push_back({lambda >= 0 ? std::sqrt(lambda) : -std::sqrt(-lambda), false, {}, {}, {}, {}});
  classify(out, request, deck);
  modes_at_deck_nodes(out, frd);
  if (request.free_free) out.total_mass = mass_from_rigid_modes(out);
  beam_section_forces(out, deck, lines, request);
  return out;
}

}  // namespace seaload
