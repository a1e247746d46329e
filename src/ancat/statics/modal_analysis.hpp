#pragma once
/// \file
/// Natural frequencies and modes of the structure linearised about a static state:
/// K_T(q₀)·φ = ω²·M·φ on the free DOFs, lowest modes by shift-invert Lanczos (Spectra) with the
/// banded factorisation of K − σM.

#include <string>

#include <Eigen/Core>

#include "ancat/assembly/system.hpp"

namespace ancat::statics {

/// Settings of the modal analysis.
struct ModalOptions {
  int mode_count = 10;       ///< number of lowest modes
  double shift_hz = 0.0;     ///< modes nearest this frequency are found (Hz)
  double tolerance = 1e-10;  ///< Lanczos convergence tolerance
  int max_restarts = 1000;   ///< Lanczos restarts
};

/// Result of a modal analysis; frequencies ascending.
struct ModalResult {
  bool converged = false;          ///< all requested modes converged
  std::string message;             ///< why it failed, if it did
  Eigen::VectorXd frequencies_hz;  ///< f_n (Hz)
  Eigen::MatrixXd modes;           ///< columns: mass-normalised mode shapes on all DOFs (0 at fixed)
};

/// Lowest natural frequencies and modes of `system` linearised about `q_static`.
ModalResult modal_analysis(const assembly::System& system, const VectorX& q_static,
                           const ModalOptions& options = {});

}  // namespace ancat::statics
