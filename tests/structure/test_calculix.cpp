// The dry structure's modes from CalculiX (ccx in the loop): a free-free and a cantilevered uniform
// beam against Euler-Bernoulli theory (frequencies, unit generalised mass, modal stress), their
// cross-sections' rigid motion at the deck's nodes, and bad decks refused with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "beam_decks.hpp"
#include "seaload/core/errors.hpp"
#include "seaload/core/files.hpp"
#include "seaload/structure/calculix.hpp"
#include "test_util.hpp"

using namespace seaload;

namespace {

// Index of the deck node at x on the axis.
size_t node_at(const DryModes& s, Real x) {
  for (size_t n = 0; n < s.node_position.size(); ++n)
    if (std::abs(s.node_position[n].x() - x) < 1e-9) return n;
  throw std::runtime_error("no node at x = " + std::to_string(x));
}

// The modes bending in the x-z plane (vertical translation dominant), in order.
std::vector<size_t> vertical_bending(const DryModes& s) {
  std::vector<size_t> out;
  for (size_t m = 0; m < s.modes.size(); ++m) {
    if (s.modes[m].rigid) continue;
    Real uy = 0, uz = 0;
    for (const Vec3& u : s.modes[m].translation) uy = std::max(uy, std::abs(u.y())), uz = std::max(uz, std::abs(u.z()));
    if (uz > 10 * uy) out.push_back(m);
  }
  return out;
}

// Newton for the part x > xc of a body bending in x-z, per unit modal amplitude: its only load in
// vacuo is the section's, F_z = -omega^2 Int_part m w dx and M_y = -Int (x - xc) f_z dx about xc
// ((x e_x) x (f e_z) = -x f e_y), trapezoids over the deflection w sampled along x.
std::pair<Real, Real> newton_for_part(const std::vector<std::pair<Real, Real>>& w, Real xc, Real omega, Real m) {
  Real fz = 0, my = 0;
  for (size_t k = 0; k + 1 < w.size(); ++k) {
    const Real x0 = std::max(w[k].first, xc), x1 = w[k + 1].first;
    if (x1 <= x0) continue;
    auto at = [&](Real x) { return w[k].second + (w[k + 1].second - w[k].second) * (x - w[k].first) / (w[k + 1].first - w[k].first); };
    const Real f0 = -omega * omega * m * at(x0), f1 = -omega * omega * m * at(x1);
    fz += 0.5 * (f0 + f1) * (x1 - x0);
    my += -0.5 * ((x0 - xc) * f0 + (x1 - xc) * f1) * (x1 - x0);
  }
  return {fz, my};
}

// w'' of the mass-normalised first free-free mode of a uniform beam (mass m per length, length L):
// beta L = 4.730, w = (cosh + cos - sigma (sinh + sin)) / sqrt(m L) of beta x (Blevins 1979).
Real free_free_curvature(Real x, Real L, Real m) {
  const Real bl = 4.730040745, beta = bl / L, sigma = (std::cosh(bl) - std::cos(bl)) / (std::sinh(bl) - std::sin(bl));
  return beta * beta * (std::cosh(beta * x) - std::cos(beta * x) - sigma * (std::sinh(beta * x) - std::sin(beta * x))) / std::sqrt(m * L);
}

}  // namespace

TEST(Calculix, FreeFreeBeamAgainstEulerBernoulli) {
  test::TempDir dir;
  const test::BeamDeck d;
  test::write_beam_deck(dir / "beam.inp", d);
  ModeRequest request;
  request.distortion_modes = 6;
  const DryModes s = run_calculix_modes(dir / "beam.inp", request, dir / "run");
  ASSERT_EQ(s.modes.size(), 12u);
  for (size_t m = 0; m < 12; ++m) EXPECT_EQ(s.modes[m].rigid, m < 6) << m;
  EXPECT_NEAR(s.total_mass / (d.mass_per_length() * d.length), 1.0, 1e-6);
  for (const char* file : {"deck.inp", "deck.dat", "deck.frd", "ccx.log"}) EXPECT_TRUE(std::filesystem::exists(dir / "run" / file)) << file;
  // omega_n = (beta_n L)^2 sqrt(E I / (m L^4)), beta_n L = 4.730, 7.853, 10.996 (Blevins 1979, table 8-1).
  const std::vector<size_t> bending = vertical_bending(s);
  ASSERT_GE(bending.size(), 3u);
  const Real scale = std::sqrt(d.youngs_modulus * d.second_moment_z() / (d.mass_per_length() * std::pow(d.length, 4)));
  const Real beta_l[] = {4.730041, 7.853205, 10.995608};
  for (size_t n = 0; n < 3; ++n) {
    const Real omega = s.modes[bending[n]].natural_frequency, expected = beta_l[n] * beta_l[n] * scale;
    std::printf("free-free bending mode %zu: ccx %.4f rad/s, Euler-Bernoulli %.4f (%+.3f %%)\n", n + 1, omega, expected, 100 * (omega / expected - 1));
    EXPECT_NEAR(omega / expected, 1.0, 0.01) << n;
  }
  // Unit generalised mass: the mean-square-one free-free shape has 2 at its ends, so the
  // mass-normalised one has 2 / sqrt(m L) there.
  const DryMode& first = s.modes[bending[0]];
  EXPECT_NEAR(std::abs(first.translation[node_at(s, 0)].z()) * std::sqrt(d.mass_per_length() * d.length) / 2, 1.0, 0.005);
  // The section's rotation is the slope of the deflection (Euler-Bernoulli: plane sections stay
  // normal to the axis): theta_y = -dw/dx, by central differences at mid-span's neighbour nodes.
  const Real x = 0.3 * d.length, h = d.length / (2 * d.elements);
  const Real slope = (first.translation[node_at(s, x + h)].z() - first.translation[node_at(s, x - h)].z()) / (2 * h);
  EXPECT_NEAR(first.rotation[node_at(s, x)].y() / -slope, 1.0, 0.01);
}

TEST(Calculix, CantileverModalStressAgainstBeamTheory) {
  // Clamped at x = 0: the first mode's bending moment M = E I w'' gives sigma = M c / I = E c w''
  // at the outer fibre c = h / 2; w the mass-normalised cantilever mode, beta L = 1.875104,
  // w = (cosh bx - cos bx - s (sinh bx - sin bx)) / sqrt(m L), s = (cosh bL + cos bL) / (sinh bL + sin bL).
  test::TempDir dir;
  test::BeamDeck d;
  d.extra = "*BOUNDARY\n1, 1, 6\n";
  test::write_beam_deck(dir / "cantilever.inp", d);
  ModeRequest request;
  request.free_free = false;
  request.distortion_modes = 2;
  const DryModes s = run_calculix_modes(dir / "cantilever.inp", request, dir / "run");
  const Real bl = 1.875104069, b = bl / d.length, sigma = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
  const Real scale = std::sqrt(d.youngs_modulus * d.second_moment_z() / (d.mass_per_length() * std::pow(d.length, 4)));
  const DryMode& mode = s.modes[0];
  EXPECT_FALSE(mode.rigid);
  EXPECT_NEAR(mode.natural_frequency / (bl * bl * scale), 1.0, 0.01);
  for (const Real x : {0.25 * d.length, 0.5 * d.length}) {
    const Real curvature = b * b * (std::cosh(b * x) + std::cos(b * x) - sigma * (std::sinh(b * x) + std::sin(b * x))) / std::sqrt(d.mass_per_length() * d.length);
    const Real expected = d.youngs_modulus * d.height / 2 * curvature;
    int found = 0;
    for (size_t q = 0; q < s.result_position.size(); ++q) {
      const Vec3& p = s.result_position[q];
      if (std::abs(p.x() - x) > 1e-9 || std::abs(std::abs(p.z()) - d.height / 2) > 1e-9 || std::abs(std::abs(p.y()) - d.width / 2) > 1e-9) continue;
      ++found;
      const Real sxx = mode.stress[q][0];
      std::printf("cantilever mode 1 at x = %.2f m, z = %+.3f m: sigma_xx %.5g Pa, beam theory %.5g (%+.3f %%)\n", x, p.z(), std::abs(sxx), expected,
                  100 * (std::abs(sxx) / expected - 1));
      EXPECT_NEAR(std::abs(sxx) / expected, 1.0, 0.01);
      EXPECT_LT(std::abs(mode.stress[q][1]) + std::abs(mode.stress[q][2]), 0.02 * std::abs(sxx));
    }
    EXPECT_EQ(found, 4) << x;  // the section's four corners
  }
}

TEST(Calculix, BadDecksAreRefusedWithTheReason) {
  test::TempDir dir;
  test::BeamDeck d;
  d.elements = 10;
  ModeRequest request;
  // ccx's own error, at the deck's line it quotes.
  test::write_beam_deck(dir / "beam.inp", d);
  std::string text = read_file(dir / "beam.inp");
  const size_t elastic = text.find("*ELASTIC\n") + 9;
  text.replace(elastic, text.find('\n', elastic) - elastic, "2.1e11, stiff");
  test::write_text(dir / "bad_material.inp", text);
  int line = 1;
  for (size_t i = 0; i < elastic; ++i) line += text[i] == '\n';
  test::expect_input_error([&] { run_calculix_modes(dir / "bad_material.inp", request, dir / "run1"); },
                           {"bad_material.inp:" + std::to_string(line), "*ERROR reading *ELASTIC", "ccx.log"});
  // Supported, where a free-free model is asked for.
  d.extra = "*BOUNDARY\n1, 1, 6\n";
  test::write_beam_deck(dir / "supported.inp", d);
  test::expect_input_error([&] { run_calculix_modes(dir / "supported.inp", request, dir / "run2"); }, {"supported.inp", "rigid-body modes, not six", "*BOUNDARY"});
  // No distortion mode in range.
  d.extra.clear();
  test::write_beam_deck(dir / "beam.inp", d);
  request.max_frequency_rad_s = 1.0;
  test::expect_input_error([&] { run_calculix_modes(dir / "beam.inp", request, dir / "run3"); }, {"no distortion mode", "below 1"});
  // Two unconnected beams: twelve zero-frequency modes.
  request.max_frequency_rad_s.reset();
  test::write_text(dir / "two.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 2, 0, 0\n4, 0, 1, 0\n5, 1, 1, 0\n6, 2, 1, 0\n"
                                    "*ELEMENT, TYPE=B32, ELSET=E\n1, 1, 2, 3\n2, 4, 5, 6\n"
                                    "*MATERIAL, NAME=M\n*ELASTIC\n2.1e11, 0.3\n*DENSITY\n7850\n"
                                    "*BEAM SECTION, ELSET=E, MATERIAL=M, SECTION=RECT\n0.1, 0.1\n0, 1, 0\n");
  test::expect_input_error([&] { run_calculix_modes(dir / "two.inp", request, dir / "run4"); }, {"zero-frequency modes", "not connected"});
  // The deck holds the model; the step is seaload's.
  test::write_text(dir / "step.inp", read_file(dir / "beam.inp") + "*STEP\n*STATIC\n*END STEP\n");
  test::expect_input_error([&] { run_calculix_modes(dir / "step.inp", request, dir / "run5"); }, {"step.inp:", "*STEP"});
  // An element naming a node the deck does not define.
  test::write_text(dir / "node.inp", "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n*ELEMENT, TYPE=B31, ELSET=E\n1, 1, 7\n");
  test::expect_input_error([&] { run_calculix_modes(dir / "node.inp", request, dir / "run6"); }, {"node.inp:5", "node 7"});
  // Without ccx on PATH: the package to install.
  const std::string path = std::getenv("PATH");
  setenv("PATH", dir.path().c_str(), 1);
  test::expect_input_error([&] { run_calculix_modes(dir / "beam.inp", request, dir / "run7"); }, {"ccx", "calculix-ccx"});
  setenv("PATH", path.c_str(), 1);
}

TEST(Calculix, PointsFarFromTheStructureAreNotMapped) {
  test::TempDir dir;
  test::BeamDeck d;
  d.elements = 10;
  test::write_beam_deck(dir / "beam.inp", d);
  const DryModes s = run_calculix_modes(dir / "beam.inp", {}, dir / "run");
  // A point beside the beam's middle moves with the section there: u + theta x r.
  const size_t mode = 6, middle = node_at(s, d.length / 2);
  const Vec3 p(d.length / 2, 0.3, -0.4);
  const Vec3 u = mode_displacement_at(s, mode, {p}, 1.0)[0];
  const Vec3 expected = s.modes[mode].translation[middle] + s.modes[mode].rotation[middle].cross(p - s.node_position[middle]);
  EXPECT_LT((u - expected).norm(), 1e-12 * expected.norm());
  test::expect_input_error([&] { mode_displacement_at(s, mode, {p, Vec3(5, 40, 0)}, 1.0); }, {"(5, 40, 0)", "40", "farther than 1 m"});
}

namespace {

// A free-free plate strip of S8R shells along x (length 10 m, width 0.5 m along y, 50 mm thick,
// Poisson 0 so that its bending stiffness is E b t^3 / 12), 20 elements.
void write_strip_deck(const std::filesystem::path& file) {
  std::ofstream o(file);
  const int n = 20;
  const double L = 10, b = 0.5;
  o << "*NODE\n";
  // Node numbers: corners 1000 + i (y = -b/2), 2000 + i (y = +b/2); midsides 3000 + i along the
  // edges (x between corners), 4000 + i across (y = 0 at corner x), 5000 + i along y = +b/2.
  for (int i = 0; i <= n; ++i) {
    const double x = L * i / n;
    o << 1000 + i << ", " << x << ", " << -b / 2 << ", 0\n" << 2000 + i << ", " << x << ", " << b / 2 << ", 0\n" << 4000 + i << ", " << x << ", 0, 0\n";
    if (i < n) o << 3000 + i << ", " << x + L / (2 * n) << ", " << -b / 2 << ", 0\n" << 5000 + i << ", " << x + L / (2 * n) << ", " << b / 2 << ", 0\n";
  }
  o << "*ELEMENT, TYPE=S8R, ELSET=STRIP\n";
  for (int i = 0; i < n; ++i)
    o << i + 1 << ", " << 1000 + i << ", " << 1001 + i << ", " << 2001 + i << ", " << 2000 + i << ", " << 3000 + i << ", " << 4001 + i << ", " << 5000 + i
      << ", " << 4000 + i << "\n";
  o << "*MATERIAL, NAME=STEEL\n*ELASTIC\n2.1e11, 0.0\n*DENSITY\n7850\n*SHELL SECTION, ELSET=STRIP, MATERIAL=STEEL\n0.05\n";
}

}  // namespace

TEST(Calculix, ShellSectionLoadsBalanceThePartsInertiaAndMatchBeamTheory) {
  // Cut at x_c, the part x > x_c: in vacuo the section load is all that accelerates it, so per unit
  // modal amplitude F = -omega^2 Int_part m phi dx and M = -omega^2 Int_part (x - x_c) e_x x m phi dx
  // (Newton for the part, with ccx's own mode shape); and the bending moment is E I w'' of the
  // mass-normalised Euler-Bernoulli mode (Blevins 1979), beta L = 4.730.
  test::TempDir dir;
  write_strip_deck(dir / "strip.inp");
  ModeRequest request;
  request.distortion_modes = 1;
  const DryModes s = run_calculix_modes(dir / "strip.inp", request, dir / "run");
  const DryMode& mode = s.modes[6];
  const Real L = 10, b = 0.5, t = 0.05, m = 7850 * b * t, EI = 2.1e11 * b * t * t * t / 12, omega = mode.natural_frequency;
  // The strip's deflection along its edge y = -b/2 (the mode bends it about y only).
  std::vector<std::pair<Real, Real>> edge;
  for (size_t k = 0; k < s.node_position.size(); ++k)
    if (std::abs(s.node_position[k].y() + b / 2) < 1e-9) edge.push_back({s.node_position[k].x(), mode.translation[k].z()});
  std::sort(edge.begin(), edge.end());
  ASSERT_EQ(edge.size(), 41u);
  // At element edges (5.0, 3.5 m) and inside one (3.3 m: the resultants linear between corners).
  for (const Real xc : {5.0, 3.5, 3.3}) {
    const Real tolerance = xc == 3.3 ? 0.02 : 0.01;
    const Vec6 load = modal_section_loads(s, {Vec3(xc, 0, 0), Vec3::UnitX()}, {}, Vec3(xc, 0, 0))[6];
    const auto [fz, my] = newton_for_part(edge, xc, omega, m);
    const Real curvature = free_free_curvature(xc, L, m);
    std::printf("strip cut at x = %.1f m: Fz %.5g N (Newton %.5g), My %.5g N m (Newton %.5g, E I w'' %.5g)\n", xc, load[2], fz, load[4], my, EI * curvature);
    EXPECT_NEAR(load[4] / my, 1.0, tolerance) << xc;
    EXPECT_NEAR(std::abs(load[4]) / (EI * std::abs(curvature)), 1.0, tolerance) << xc;
    if (xc == 5.0) {
      EXPECT_LT(std::abs(load[2]), 1e-6 * std::abs(load[4]));  // the symmetric mode's shear vanishes at mid-length
    } else {
      // The transverse shear, from one brick through the thickness, is the least accurate
      // resultant: 1.1 % at 3.5 m, 0.1 % at 3.3 m.
      EXPECT_NEAR(load[2] / fz, 1.0, 0.02) << xc;
    }
    // Nothing in the other directions (the mode bends about y only).
    for (int c : {0, 1, 3, 5}) EXPECT_LT(std::abs(load[c]) * (c >= 3 ? 1.0 : L), 1e-3 * std::abs(load[4])) << c;
  }
  test::expect_input_error([&] { modal_section_loads(s, {Vec3(20, 0, 0), Vec3::UnitX()}, {}, Vec3::Zero()); }, {"crosses none of the structural model's beams and shells"});
}

TEST(Calculix, APointNextToAShellMovesWithItsMidSurface) {
  // Beside a shell the point takes the translation interpolated linearly over the nearest element's
  // corners (no rotation): at a corner that node's, between two corners their mean.
  test::TempDir dir;
  write_strip_deck(dir / "strip.inp");
  ModeRequest request;
  request.distortion_modes = 1;
  const DryModes s = run_calculix_modes(dir / "strip.inp", request, dir / "run");
  auto node = [&](Real x, Real y) {
    for (size_t k = 0; k < s.node_position.size(); ++k)
      if ((s.node_position[k] - Vec3(x, y, 0)).norm() < 1e-9) return k;
    throw std::runtime_error("no node");
  };
  const size_t mode = 6;
  const Vec3 corner = mode_displacement_at(s, mode, {Vec3(3.0, -0.25, 0.3)}, 1.0)[0];
  EXPECT_LT((corner - s.modes[mode].translation[node(3.0, -0.25)]).norm(), 1e-12);
  const Vec3 between = mode_displacement_at(s, mode, {Vec3(3.25, 0.25, -0.2)}, 1.0)[0];
  const Vec3 mean = 0.5 * (s.modes[mode].translation[node(3.0, 0.25)] + s.modes[mode].translation[node(3.5, 0.25)]);
  EXPECT_LT((between - mean).norm(), 1e-12 * mean.norm());
  // The mid-surface's translation: the mean of the shell's faces, so no in-plane motion in bending;
  // its rotation about the strip's width is the deflection's slope, theta_y = -dw/dx.
  EXPECT_LT(std::abs(corner.x()), 1e-3 * std::abs(corner.z()));
  const Real slope = (s.modes[mode].translation[node(3.5, -0.25)].z() - s.modes[mode].translation[node(2.5, -0.25)].z()) / 1.0;
  EXPECT_NEAR(s.modes[mode].rotation[node(3.0, -0.25)].y() / -slope, 1.0, 0.01);
  EXPECT_LT(std::abs(s.modes[mode].rotation[node(3.0, -0.25)].z()), 1e-6 * std::abs(slope));  // none about the normal
}

TEST(Calculix, APointBeyondAShellsEdgeFollowsTheBeamItLiesAlongside) {
  // A beam along x (0 to 10 m) carrying a shell web above it (x 2 to 8 m, z 0 to 2 m, sharing the
  // beam's nodes): a point 0.3 m beyond the web's end is nearer the web's edge than the beam's
  // axis, but lies alongside the beam only, so it moves rigidly with the beam's section there.
  test::TempDir dir;
  std::ofstream o(dir / "web.inp");
  o << "*NODE\n";
  for (int i = 0; i <= 20; ++i) o << i + 1 << ", " << 0.5 * i << ", 0, 0\n";  // beam nodes every 0.5 m
  for (int i = 4; i <= 16; ++i) o << 100 + i << ", " << 0.5 * i << ", 0, 1\n" << 200 + i << ", " << 0.5 * i << ", 0, 2\n";
  o << "*ELEMENT, TYPE=B32, ELSET=BEAM\n";
  for (int e = 0; e < 10; ++e) o << e + 1 << ", " << 2 * e + 1 << ", " << 2 * e + 2 << ", " << 2 * e + 3 << "\n";
  o << "*ELEMENT, TYPE=S8R, ELSET=WEB\n";
  for (int e = 0; e < 6; ++e) {
    const int i = 4 + 2 * e;  // corner stations i, i + 2
    o << 11 + e << ", " << i + 1 << ", " << i + 3 << ", " << 202 + i << ", " << 200 + i << ", " << i + 2 << ", " << 102 + i << ", " << 201 + i << ", "
      << 100 + i << "\n";
  }
  o << "*MATERIAL, NAME=STEEL\n*ELASTIC\n2.1e11, 0.3\n*DENSITY\n7850\n*BEAM SECTION, ELSET=BEAM, MATERIAL=STEEL, SECTION=RECT\n0.3, 0.3\n0, 1, 0\n"
       "*SHELL SECTION, ELSET=WEB, MATERIAL=STEEL\n0.02\n";
  o.close();
  ModeRequest request;
  request.distortion_modes = 2;
  const DryModes s = run_calculix_modes(dir / "web.inp", request, dir / "run");
  size_t at = 0;
  for (size_t k = 0; k < s.node_position.size(); ++k)
    if ((s.node_position[k] - Vec3(8.5, 0, 0)).norm() < 1e-9) at = k;
  for (size_t mode = 6; mode < s.modes.size(); ++mode) {
    const Vec3 p(8.3, 0.1, 2.0), u = mode_displacement_at(s, mode, {p}, 3.0)[0];
    // Between beam nodes 8.0 and 8.5 m: interpolated section motion, u + theta x (p - axis point).
    size_t before = 0;
    for (size_t k = 0; k < s.node_position.size(); ++k)
      if ((s.node_position[k] - Vec3(8.0, 0, 0)).norm() < 1e-9) before = k;
    const DryMode& m = s.modes[mode];
    const Real t = 0.6;
    const Vec3 axis(8.3, 0, 0), translation = (1 - t) * m.translation[before] + t * m.translation[at], rotation = (1 - t) * m.rotation[before] + t * m.rotation[at];
    const Vec3 expected = translation + rotation.cross(p - axis);
    EXPECT_LT((u - expected).norm(), 1e-9 * expected.norm()) << mode;
  }
}

TEST(Calculix, BeamSectionLoadsBalanceThePartsInertia) {
  // ccx's beam section forces (its second run, 2D output) where a plane cuts the free-free beam,
  // against Newton for the part beyond the cut (F = -omega^2 Int m phi dx) and E I w'' of the
  // Euler-Bernoulli mode; the cut's normal either way gives the two parts' equal and opposite loads.
  test::TempDir dir;
  const test::BeamDeck d;
  test::write_beam_deck(dir / "beam.inp", d);
  ModeRequest request;
  request.distortion_modes = 2;
  const DryModes s = run_calculix_modes(dir / "beam.inp", request, dir / "run");
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "section_forces" / "deck.frd"));
  const size_t mode = vertical_bending(s).at(0);
  const Real m = d.mass_per_length(), L = d.length, omega = s.modes[mode].natural_frequency;
  std::vector<std::pair<Real, Real>> axis;
  for (size_t k = 0; k < s.node_position.size(); ++k) axis.push_back({s.node_position[k].x(), s.modes[mode].translation[k].z()});
  std::sort(axis.begin(), axis.end());
  for (const Real xc : {5.0, 3.3}) {
    const Vec6 load = modal_section_loads(s, {Vec3(xc, 0, 0), Vec3::UnitX()}, {}, Vec3(xc, 0, 0))[mode];
    const Vec6 other = modal_section_loads(s, {Vec3(xc, 0, 0), -Vec3::UnitX()}, {}, Vec3(xc, 0, 0))[mode];
    const auto [fz, my] = newton_for_part(axis, xc, omega, m);
    const Real curvature = free_free_curvature(xc, L, m);
    const Real ei = d.youngs_modulus * d.second_moment_z();
    std::printf("beam cut at x = %.1f m: Fz %.5g N (Newton %.5g), My %.5g N m (Newton %.5g, E I w'' %.5g)\n", xc, load[2], fz, load[4], my, ei * curvature);
    EXPECT_NEAR(load[4] / my, 1.0, 0.01) << xc;
    EXPECT_NEAR(std::abs(load[4]) / (ei * std::abs(curvature)), 1.0, 0.01) << xc;
    if (xc != 5.0) {
      EXPECT_NEAR(load[2] / fz, 1.0, 0.02) << xc;
    }
    EXPECT_LT((load + other).norm(), 1e-9 * load.norm()) << xc;
  }
}
