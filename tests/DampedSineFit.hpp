#pragma once
// Test helper: the damped sine that best fits a sampled signal,
//   eta = a + b t + exp(-lambda t) (C cos wt + S sin wt),
// linear least squares in a, b, C, S for each (w, lambda) of a fine grid, the best fit kept.
// The line a + b t takes a slow drift of the mean level (particles settling). Every sample
// counts, so the estimate does not hinge on a few zero crossings of a late, small oscillation,
// which a gauge's particle-scale noise moves by several percent of a period.

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

namespace sph::test {

struct DampedSine {
    double omega = 0.0;  ///< [rad/s]
    double lambda = 0.0; ///< decay rate [1/s]: the amplitude keeps exp(-lambda T) per period T
};

/// Samples with t > tStart; omega searched in [0.85, 1.15] omegaGuess, lambda in [0, 2].
inline DampedSine fitDampedSine(const std::vector<double>& t, const std::vector<double>& eta,
                                double omegaGuess, double tStart) {
    double bestResidual = std::numeric_limits<double>::max();
    DampedSine best;
    for (int iw = 0; iw <= 600; ++iw) {
        const double ww = omegaGuess * (0.85 + 0.3 * iw / 600.0);
        for (int il = 0; il <= 200; ++il) {
            const double lambda = 2.0 * il / 200.0;
            Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
            Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
            double ee = 0.0;
            for (std::size_t i = 0; i < t.size(); ++i) {
                if (t[i] <= tStart) continue;
                const double env = std::exp(-lambda * t[i]);
                const Eigen::Vector4d basis(1.0, t[i], env * std::cos(ww * t[i]),
                                            env * std::sin(ww * t[i]));
                normal += basis * basis.transpose();
                rhs += basis * eta[i];
                ee += eta[i] * eta[i];
            }
            const Eigen::Vector4d c = normal.ldlt().solve(rhs);
            const double residual = ee - c.dot(rhs); // |A c - eta|^2 at the optimum
            if (residual < bestResidual) {
                bestResidual = residual;
                best = {ww, lambda};
            }
        }
    }
    return best;
}

} // namespace sph::test
