#pragma once
// The model's constants, each with one home: the forces, the state, the reward, the episode
// and the metrics all read them from here (docs/MODEL.md gives the paper's words for each).
namespace sfgm {

// m of eq. (1): the Pioneer 3-DX's mass (Sec. IV-C-1); also the mass of its Box2D body.
constexpr double kRobotMass_kg = 20.0;

// mu_rho of eq. (9): the distance the coordination force holds the partner at (Sec. IV-C-1).
constexpr double kPartnerComfort_m = 2.2;

// The comfort band around mu_rho: p0 below its near edge, p2 beyond its far edge (Table I,
// Fig. 3a); the lag penalty counts distance beyond the far edge. The metrics read the same
// band as mu_rho +- kComfortBandHalfWidth_m.
constexpr double kComfortBandNear_m = 1.7;
constexpr double kComfortBandFar_m = 2.7;
constexpr double kComfortBandHalfWidth_m = 0.5;

// Beyond this distance the partner counts as lost: the episode ends, the state no longer
// sees the partner, and the metrics count a loss.
constexpr double kPartnerLost_m = 5.0;

}  // namespace sfgm
