#pragma once
// The recording's field tables (docs/RECORDING.md): one list per struct drives both writing
// (trajectory_write.cpp) and reading (trajectory_read.cpp), so the two cannot disagree.
#include <array>

#include "core/sim/trajectory.hpp"

namespace sfgm::trajectory_fields {

// ---- field tables: one list per struct drives both writing and reading ----

template <class T>
struct DoubleField {
  const char* name;
  double T::*member;
};
template <class T>
struct VecField {
  const char* name;
  Vec2 T::*member;
};
template <class T>
struct BoolField {
  const char* name;
  bool T::*member;
};

inline const std::array<VecField<ForceBreakdown>, 15> kForceVectors = {{
    {"F_g", &ForceBreakdown::F_g},
    {"F_kappa", &ForceBreakdown::F_kappa},
    {"F_h", &ForceBreakdown::F_h},
    {"F_nav", &ForceBreakdown::F_nav},
    {"F_rho", &ForceBreakdown::F_rho},
    {"F_alpha", &ForceBreakdown::F_alpha},
    {"F_beta", &ForceBreakdown::F_beta},
    {"F_coord", &ForceBreakdown::F_coord},
    {"F_guide", &ForceBreakdown::F_guide},
    {"f_soc_kappa", &ForceBreakdown::f_soc_kappa},
    {"f_phy_kappa", &ForceBreakdown::f_phy_kappa},
    {"f_soc_h", &ForceBreakdown::f_soc_h},
    {"f_phy_h", &ForceBreakdown::f_phy_h},
    {"f_soc_rho", &ForceBreakdown::f_soc_rho},
    {"f_phy_rho", &ForceBreakdown::f_phy_rho},
}};
inline const std::array<DoubleField<ForceBreakdown>, 12> kForceScalars = {{
    {"d_R_kappa", &ForceBreakdown::d_R_kappa},
    {"r_R_kappa", &ForceBreakdown::r_R_kappa},
    {"phi_kappa_rad", &ForceBreakdown::phi_kappa_rad},
    {"omega_kappa", &ForceBreakdown::omega_kappa},
    {"d_R_h", &ForceBreakdown::d_R_h},
    {"r_R_h", &ForceBreakdown::r_R_h},
    {"phi_h_rad", &ForceBreakdown::phi_h_rad},
    {"omega_h", &ForceBreakdown::omega_h},
    {"d_R_rho", &ForceBreakdown::d_R_rho},
    {"phi_rho_rad", &ForceBreakdown::phi_rho_rad},
    {"alpha_rad", &ForceBreakdown::alpha_rad},
    {"beta_rad", &ForceBreakdown::beta_rad},
}};
inline const std::array<BoolField<ForceBreakdown>, 3> kForceFlags = {{
    {"kappa_active", &ForceBreakdown::kappa_active},
    {"h_active", &ForceBreakdown::h_active},
    {"partner_present", &ForceBreakdown::partner_present},
}};
inline const std::array<DoubleField<PartnerFeatures>, 7> kPartnerFeatureFields = {{
    {"rho_m", &PartnerFeatures::rho_m},
    {"alpha_rad", &PartnerFeatures::alpha_rad},
    {"beta_rad", &PartnerFeatures::beta_rad},
    {"phi_rad", &PartnerFeatures::phi_rad},
    {"movement_direction_rad", &PartnerFeatures::movement_direction_rad},
    {"head_direction_rad", &PartnerFeatures::head_direction_rad},
    {"speed_mps", &PartnerFeatures::speed_mps},
}};
inline const std::array<DoubleField<RewardTerms>, 7> kRewardFields = {{
    {"r_theta", &RewardTerms::r_theta},
    {"r_kappa", &RewardTerms::r_kappa},
    {"r_h", &RewardTerms::r_h},
    {"r_partner", &RewardTerms::r_partner},
    {"r_success", &RewardTerms::r_success},
    {"r_turn", &RewardTerms::r_turn},
    {"r_lag", &RewardTerms::r_lag},
}};

// Optional (docs/RECORDING.md): only frames that carry them (Frame::people_forces).
inline const std::array<VecField<PersonForces>, 5> kPersonForceFields = {{
    {"goal", &PersonForces::goal},
    {"people", &PersonForces::people},
    {"robot", &PersonForces::robot},
    {"anticipation", &PersonForces::anticipation},
    {"walls", &PersonForces::walls},
}};

inline constexpr std::array<EpisodeStatus, 5> kStatuses = {EpisodeStatus::running, EpisodeStatus::success,
                                                           EpisodeStatus::collision, EpisodeStatus::partner_lost,
                                                           EpisodeStatus::timeout};

inline const char* head_model_label(HeadModel m) {
  switch (m) {
    case HeadModel::look_at_robot:
      return "look_at_robot";
    case HeadModel::sinusoidal:
      return "sinusoidal";
    case HeadModel::sigmoid_turn:
      return "sigmoid_turn";
  }
  return "look_at_robot";
}
inline constexpr std::array<HeadModel, 3> kHeadModels = {HeadModel::look_at_robot, HeadModel::sinusoidal,
                                                         HeadModel::sigmoid_turn};

inline constexpr std::array<BodyKind, 4> kBodyKinds = {BodyKind::robot, BodyKind::partner, BodyKind::person,
                                                       BodyKind::obstacle};

}  // namespace sfgm::trajectory_fields
