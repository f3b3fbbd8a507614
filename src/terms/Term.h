#pragma once
// The physics of a pair loop as composable terms (namespace tfsph::term) (docs/architecture.md,
// "Terms"). A term is one small struct in its own file, in the paper's terms and with its equation
// number:
//
//   struct Continuity {
//       static constexpr const char* name = "continuity (Eq. 1)";
//       static constexpr unsigned reads = column::mass;     // neighbour columns it reads
//       static constexpr unsigned writes = sum::densityRate; // sums it adds to
//       template <class I, class N, class P, class K, class A>
//       static void add(const I& i, const N& n, std::uint32_t j, const P& pair, const K& k,
//                       A& acc);
//   };
//
// A gather loop (GatherLoop.h) fuses a TermList into one pass over a particle's neighbours: the
// pair geometry is computed once, then every term adds its part (a fold, inlined: no virtual
// call, no allocation, no branch per term). A material assembles the list from the case's
// selection once per set pair (Optional<on, T>), so a scene runs no term it does not enable, and
// its pair copies hold only the columns its terms read.

#include <string>
#include <type_traits>
#include <vector>

namespace tfsph {

/// The neighbour columns a term reads (bit flags of a pair copy such as PairFields).
namespace column {
inline constexpr unsigned position = 1u << 0;
inline constexpr unsigned velocity = 1u << 1;
inline constexpr unsigned laminarVelocity = 1u << 2; ///< walls: the no-slip velocity
inline constexpr unsigned density = 1u << 3;
inline constexpr unsigned densityDeviation = 1u << 4; ///< rho - rho0 (intrinsic in a mixture)
inline constexpr unsigned pressure = 1u << 5;         ///< p / rho^2, or p (volume form)
inline constexpr unsigned soundSpeed = 1u << 6;
inline constexpr unsigned mass = 1u << 7;
inline constexpr unsigned volume = 1u << 8; ///< m / rho
inline constexpr unsigned stress = 1u << 9; ///< sigma / rho^2 (soil)
inline constexpr unsigned artificialStress = 1u << 10;
inline constexpr unsigned stressComponents = 1u << 11; ///< sigma itself (stress diffusion)
inline constexpr unsigned mirrorVelocity = 1u << 12;   ///< walls: velocity seen by grad v
inline constexpr unsigned solidFraction = 1u << 13;
inline constexpr unsigned liquidFraction = 1u << 14;
inline constexpr unsigned porePressure = 1u << 15;
inline constexpr unsigned dragCoefficient = 1u << 16;
inline constexpr unsigned densityRate = 1u << 17; ///< d rho / dt (the soil's, Eq. 24 normalised)
inline constexpr unsigned normaliser = 1u << 18;  ///< the water's 1 / Eq. 23's normalisation
} // namespace column

/// The per-particle sums a term adds to.
namespace sum {
inline constexpr unsigned acceleration = 1u << 0;
inline constexpr unsigned densityRate = 1u << 1;
inline constexpr unsigned timeStep = 1u << 2; ///< the signal speed of the CFL limit
inline constexpr unsigned pressureGradient = 1u << 3;
inline constexpr unsigned velocityGradient = 1u << 4;
inline constexpr unsigned stressRate = 1u << 5;
inline constexpr unsigned kernelSum = 1u << 6; ///< Shepard sums (walls)
inline constexpr unsigned liquidFractionRate = 1u << 7;
inline constexpr unsigned volumeSum = 1u << 8;     ///< the solid and soil volume sums of Eq. 23
inline constexpr unsigned wallContact = 1u << 9;   ///< a Coulomb wall's push on a soil particle
inline constexpr unsigned kernelMoment = 1u << 10; ///< the kernel's first moment (correction)
} // namespace sum

/// A term left out by the case: adds nothing, reads nothing, and compiles away.
struct NoTerm {
    static constexpr const char* name = nullptr;
    static constexpr unsigned reads = 0, writes = 0;
    template <class... Args> static void add(const Args&...) {}
};

/// Calls f(std::integral_constant<bool, b>): how a material turns a case's switch into the
/// instantiation of a loop, once per set pair and rate evaluation, never per pair.
template <class F> void withBool(bool b, F&& f) {
    if (b)
        f(std::true_type{});
    else
        f(std::false_type{});
}

/// Term T where the case enables it, NoTerm otherwise.
template <bool on, class T> using Optional = std::conditional_t<on, T, NoTerm>;

/// The terms of one gather loop, in the order they add.
template <class... Terms> struct TermList {
    static constexpr unsigned reads = (0u | ... | Terms::reads);
    static constexpr unsigned writes = (0u | ... | Terms::writes);
    template <class... Args> static void add(Args&&... args) { (Terms::add(args...), ...); }
    /// The terms' names, for the scene report.
    static std::vector<std::string> names() {
        std::vector<std::string> out;
        (append(out, Terms::name), ...);
        return out;
    }

private:
    static void append(std::vector<std::string>& out, const char* name) {
        if (name) out.emplace_back(name);
    }
};

} // namespace tfsph
