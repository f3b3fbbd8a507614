#pragma once
// Elastic-perfectly plastic Drucker-Prager soil (seed paper Eqs. 10-17, 27-28; Bui et al.
// 2008): F = sqrt(J2) + alpha I1 - k. The flow rules differ only in the plastic potential
// g = sqrt(J2) + beta I1, so the associated (beta = alpha) and non-associated
// (beta = tan(psi) / 6, or the seed paper's 3 sin psi) laws derive from this class and give beta.

#include "models/soil/SoilLaw.h"

namespace tfsph {

/// How alpha and k follow from the Mohr-Coulomb friction angle and cohesion.
enum class DruckerPragerFit {
    planeStrain, ///< Eqs. 12-13, exact for plane-strain plastic flow
    compression, ///< outer cone through the triaxial compression corners (3D)
    extension,   ///< inner cone through the triaxial extension corners (3D)
};

struct DruckerPragerCoefficients {
    double alpha, k;
};

class DruckerPrager : public SoilLaw {
public:
    /// Reads frictionAngle [deg], cohesion [Pa] and fit (auto: planeStrain in 2D, compression
    /// in 3D).
    explicit DruckerPrager(const Dictionary& dict);

    void setDimension(int dimension) override;
    StressRate rate(const Tensor3& sigma, const DeformationRate& d, double psi,
                    double dt) const override;
    double returnToYieldSurface(Tensor3& sigma, double psi) const override;
    double yieldFunction(const Tensor3& sigma, double psi) const override;
    bool yields() const override { return true; }
    double plasticModulus(double psi) const override;
    double frictionAngle() const override;
    std::string describe() const override;

    /// alpha and k for the apparent friction angle theta + psi (Eqs. 12-13 for plane strain).
    DruckerPragerCoefficients coefficients(double psi) const;
    DruckerPragerFit fit() const { return fit_; }

protected:
    /// The slope beta of the plastic potential g = sqrt(J2) + beta I1 for closure angle psi.
    virtual double potentialSlope(double psi) const = 0;
    virtual std::string flowRule() const = 0;

private:
    double theta_, cohesion_;
    std::string fitName_;
    DruckerPragerFit fit_ = DruckerPragerFit::planeStrain;
};

} // namespace tfsph
