// Least-squares response-surface fit with the ANOVA a paper reports: coefficients with
// standard errors, R^2 / adjusted / predicted (PRESS), per-term partial (type III) sums of
// squares with F and p, the model F test, and lack of fit against pure error when runs are
// replicated. Solved by Eigen's column-pivoting Householder QR; F and t tails from
// Boost.Math. ROS-free.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "agri_machine_stack/doe/model_terms.hpp"

namespace agri_machine_stack {
namespace doe {

struct AnovaRow {
  std::string source;  ///< "model", a term name, "residual", "lack_of_fit", "pure_error", "total"
  double ss = 0.0;
  int df = 0;
  double ms = 0.0;  ///< NaN where not defined (total)
  double f = 0.0;   ///< NaN where not defined
  double p = 0.0;   ///< NaN where not defined
};

struct FitResult {
  std::vector<std::string> factors;
  std::string response;
  std::vector<Term> terms;
  Eigen::VectorXd coefficients;
  Eigen::VectorXd std_errors;
  Eigen::VectorXd t_values;
  Eigen::VectorXd p_values;  ///< two-sided t tests
  double r2 = 0.0, r2_adj = 0.0, r2_pred = 0.0, press = 0.0;
  double sse = 0.0, sst = 0.0, mse = 0.0;
  int n = 0, df_residual = 0;
  std::vector<AnovaRow> anova;
  std::vector<std::string> removed;  ///< terms dropped by backward elimination, in order

  double predict(const double* x) const;
  std::vector<std::string> termNames() const;
  const AnovaRow& row(const std::string& source) const;  ///< throws DoeError
};

/// Fits y = sum_j b_j term_j(x). x: n runs x k factors. Throws DoeError: too few runs, a rank
/// deficient model (naming the aliased terms), a constant response, non-finite data.
FitResult fitModel(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                   const std::vector<Term>& terms, const std::vector<std::string>& factors,
                   const std::string& response);

/// Backward elimination: refits after dropping the non-intercept term with the largest
/// p > alpha, until none is left. With `hierarchy`, a term that a remaining higher-order
/// term contains is kept.
FitResult pruneModel(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, FitResult fit,
                     double alpha, bool hierarchy);

/// Upper-tail p of F(d1, d2) and two-sided p of t(df).
double fTailP(double f, int d1, int d2);
double tTwoSidedP(double t, int df);

}  // namespace doe
}  // namespace agri_machine_stack
