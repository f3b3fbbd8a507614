#pragma once
// Surge-front comparison with Martin & Moyce (1952), Phil. Trans. R. Soc. A 244, Table 2:
// a column a x n^2 a (n^2 = 2) collapsing on a dry floor; Z = x_front / a against
// T = n t sqrt(g / a). Metric: RMS of (Z_sim - Z_exp) / Z_exp over 0.84 <= T <= 3.0, with no
// time shift and with the best global shift |dT| <= 0.3 (the experiment's gate delay).

#include <string>
#include <vector>

namespace tfsph {

struct FrontPoint {
    double T, Z;
};

struct FrontScore {
    double rmsNoShift = 0.0; ///< relative RMS error with no time shift
    double rmsShifted = 0.0; ///< relative RMS error with the best shift
    double shift = 0.0;      ///< the best shift dT (experiment time = simulation time + dT)
    int points = 0;          ///< experimental points compared
};

/// Reads the T,Z table of tests/data/damBreak_MartinMoyce1952_n2.csv ('#' comments).
std::vector<FrontPoint> readMartinMoyce(const std::string& path);

/// Converts (t [s], x_front [m]) to (T, Z) for a column of width a [m] and height n2 a.
std::vector<FrontPoint> nondimensionalFront(const std::vector<double>& t,
                                            const std::vector<double>& xFront, double a, double g,
                                            double n2 = 2.0);

FrontScore scoreFront(const std::vector<FrontPoint>& simulated,
                      const std::vector<FrontPoint>& experiment, double Tmin = 0.84,
                      double Tmax = 3.0, double maxShift = 0.3);

} // namespace tfsph
