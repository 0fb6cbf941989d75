// Short-term statistics of a narrow- or broad-banded Gaussian response from its spectral moments
// (in encounter frequency).
#pragma once
#include "seaload/stats/transfer_function.hpp"

namespace seaload {

struct ShortTermStatistics {
  Real rms = 0;                       // sqrt(m0)
  Real significant_amplitude = 0;     // 2 sqrt(m0)
  Real significant_double_amplitude = 0;  // 4 sqrt(m0)
  Real tz = 0;                        // 2 pi sqrt(m0/m2), s
  Real t1 = 0;                        // 2 pi m0/m1, s
  Real bandwidth = 0;                 // epsilon = sqrt(1 - m2^2/(m0 m4))
  Real cycles = 0;                    // duration / Tz
  Real most_probable_maximum = 0;     // sqrt(2 m0 ln N)
  Real expected_maximum = 0;          // Cartwright & Longuet-Higgins (1956) asymptotic mean
};

ShortTermStatistics short_term_statistics(const ResponseMoments& m, Real duration_s);

// P(amplitude > a) for a narrow-banded response: exp(-a^2 / (2 m0)) (Rayleigh).
Real rayleigh_exceedance(Real a, Real m0);
// P(maximum > x) of the Rice distribution of maxima with bandwidth epsilon (Cartwright &
// Longuet-Higgins 1956): 1 - Phi(x/(eps s)) + sqrt(1-eps^2) exp(-x^2/2m0) Phi(sqrt(1-eps^2) x/(eps s)).
Real rice_exceedance(Real x, Real m0, Real epsilon);
// The level the largest of N Rayleigh maxima stays below with probability p:
// exp(-N exp(-x^2/2m0)) = p.
Real maximum_fractile(Real m0, Real cycles, Real p);

}  // namespace seaload
