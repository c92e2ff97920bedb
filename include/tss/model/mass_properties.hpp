#pragma once
// Mass and inertia of the rigid body (body axes, x forward, z down; Ixz as in eq. 3).
#include "tss/core/state.hpp"

namespace tss::model {

struct MassProperties {
  double mass_kg = 0.0;
  double Ixx_kgm2 = 0.0;
  double Iyy_kgm2 = 0.0;
  double Izz_kgm2 = 0.0;
  double Ixz_kgm2 = 0.0;  // product of inertia, I = [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz]

  core::Matrix3<double> inertia_B() const {
    core::Matrix3<double> I;
    I << Ixx_kgm2, 0.0, -Ixz_kgm2,  //
        0.0, Iyy_kgm2, 0.0,         //
        -Ixz_kgm2, 0.0, Izz_kgm2;
    return I;
  }
  bool is_valid() const {
    return mass_kg > 0.0 && Ixx_kgm2 > 0.0 && Iyy_kgm2 > 0.0 && Izz_kgm2 > 0.0 &&
           Ixx_kgm2 * Izz_kgm2 > Ixz_kgm2 * Ixz_kgm2;
  }
};

}  // namespace tss::model
