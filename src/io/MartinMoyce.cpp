#include "io/MartinMoyce.h"

#include "core/Error.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace tfsph {

std::vector<FrontPoint> readMartinMoyce(const std::string& path) {
    std::ifstream in(path);
    if (!in) inputError("{}: cannot open the Martin & Moyce data file", path);
    std::vector<FrontPoint> out;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty() || line[0] == '#' || line.rfind("T,", 0) == 0) continue;
        std::istringstream ss(line);
        FrontPoint p;
        char comma;
        if (!(ss >> p.T >> comma >> p.Z) || comma != ',')
            inputError("{}:{}: expected 'T,Z' numbers, found '{}'", path, lineNo, line);
        out.push_back(p);
    }
    return out;
}

std::vector<FrontPoint> nondimensionalFront(const std::vector<double>& t,
                                            const std::vector<double>& xFront, double a, double g,
                                            double n2) {
    std::vector<FrontPoint> out;
    const double scale = std::sqrt(n2) * std::sqrt(g / a);
    for (std::size_t k = 0; k < t.size(); ++k) out.push_back({t[k] * scale, xFront[k] / a});
    return out;
}

namespace {
/// Linear interpolation of Z at T; NaN outside the simulated range.
double zAt(const std::vector<FrontPoint>& s, double T) {
    if (s.empty() || T < s.front().T || T > s.back().T)
        return std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 1; k < s.size(); ++k)
        if (T <= s[k].T) {
            double w = (T - s[k - 1].T) / (s[k].T - s[k - 1].T);
            return s[k - 1].Z + w * (s[k].Z - s[k - 1].Z);
        }
    return s.back().Z;
}

double rms(const std::vector<FrontPoint>& s, const std::vector<FrontPoint>& e, double Tmin,
           double Tmax, double shift, int& points) {
    double sum = 0.0;
    points = 0;
    for (const auto& p : e) {
        if (p.T < Tmin || p.T > Tmax) continue;
        double z = zAt(s, p.T - shift);
        if (std::isnan(z)) return std::numeric_limits<double>::infinity();
        sum += std::pow((z - p.Z) / p.Z, 2);
        ++points;
    }
    return points ? std::sqrt(sum / points) : std::numeric_limits<double>::infinity();
}
} // namespace

FrontScore scoreFront(const std::vector<FrontPoint>& simulated,
                      const std::vector<FrontPoint>& experiment, double Tmin, double Tmax,
                      double maxShift) {
    FrontScore score;
    score.rmsNoShift = rms(simulated, experiment, Tmin, Tmax, 0.0, score.points);
    score.rmsShifted = score.rmsNoShift;
    const int steps = 120;
    for (int k = -steps; k <= steps; ++k) {
        double shift = maxShift * k / steps;
        int n = 0;
        double r = rms(simulated, experiment, Tmin, Tmax, shift, n);
        if (r < score.rmsShifted) {
            score.rmsShifted = r;
            score.shift = shift;
        }
    }
    return score;
}

} // namespace tfsph
