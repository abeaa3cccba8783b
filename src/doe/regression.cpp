#include "agri_machine_stack/doe/regression.hpp"

#include <Eigen/QR>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace agri_machine_stack {
namespace doe {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::MatrixXd modelMatrix(const Eigen::MatrixXd& x, const std::vector<Term>& terms) {
  Eigen::MatrixXd m(x.rows(), static_cast<Eigen::Index>(terms.size()));
  std::vector<double> row(x.cols());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    for (Eigen::Index c = 0; c < x.cols(); ++c) row[c] = x(i, c);
    for (size_t j = 0; j < terms.size(); ++j) m(i, j) = terms[j].evaluate(row.data());
  }
  return m;
}

double residualSS(const Eigen::MatrixXd& xm, const Eigen::VectorXd& y) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(xm);
  const Eigen::VectorXd b = qr.solve(y);
  return (y - xm * b).squaredNorm();
}

/// Pure error: runs with identical factor settings form replicate groups.
void pureError(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double& ss, int& df) {
  std::map<std::vector<double>, std::vector<double>> groups;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    std::vector<double> key(x.cols());
    for (Eigen::Index c = 0; c < x.cols(); ++c) key[c] = x(i, c);
    groups[key].push_back(y(i));
  }
  ss = 0.0;
  df = 0;
  for (const auto& g : groups) {
    if (g.second.size() < 2) continue;
    double mean = 0.0;
    for (double v : g.second) mean += v;
    mean /= static_cast<double>(g.second.size());
    for (double v : g.second) ss += (v - mean) * (v - mean);
    df += static_cast<int>(g.second.size()) - 1;
  }
}

}  // namespace

double fTailP(double f, int d1, int d2) {
  if (!(d1 > 0 && d2 > 0) || !std::isfinite(f)) return kNaN;
  if (f <= 0.0) return 1.0;
  boost::math::fisher_f dist(d1, d2);
  return boost::math::cdf(boost::math::complement(dist, f));
}

double tTwoSidedP(double t, int df) {
  if (df <= 0 || !std::isfinite(t)) return kNaN;
  boost::math::students_t dist(df);
  return 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
}

double FitResult::predict(const double* x) const {
  double v = 0.0;
  for (size_t j = 0; j < terms.size(); ++j) v += coefficients(j) * terms[j].evaluate(x);
  return v;
}

std::vector<std::string> FitResult::termNames() const {
  std::vector<std::string> n;
  for (const auto& t : terms) n.push_back(t.name(factors));
  return n;
}

const AnovaRow& FitResult::row(const std::string& source) const {
  for (const auto& r : anova) {
    if (r.source == source) return r;
  }
  throw DoeError("no ANOVA row \"" + source + "\"");
}

FitResult fitModel(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                   const std::vector<Term>& terms, const std::vector<std::string>& factors,
                   const std::string& response) {
  const int n = static_cast<int>(y.size());
  const int p = static_cast<int>(terms.size());
  if (x.rows() != y.size()) throw DoeError("factor and response row counts differ");
  if (!x.allFinite() || !y.allFinite()) throw DoeError("the data hold NaN or Inf");
  if (n <= p) {
    throw DoeError("too few runs for the model: " + std::to_string(n) + " runs for " +
                   std::to_string(p) + " terms (need more runs than terms)");
  }
  const double mean = y.mean();
  const double sst = (y.array() - mean).square().sum();
  if (!(sst > 1e-12 * std::max(1.0, mean * mean) * n)) {
    std::ostringstream ss;
    ss << "response \"" << response << "\" is constant (" << mean << " in all " << n << " runs)";
    throw DoeError(ss.str());
  }
  const Eigen::MatrixXd xm = modelMatrix(x, terms);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(xm);
  qr.setThreshold(1e-10);
  if (qr.rank() < p) {
    FitResult names;
    names.factors = factors;
    names.terms = terms;
    std::string aliased;
    const auto perm = qr.colsPermutation().indices();
    for (int j = static_cast<int>(qr.rank()); j < p; ++j) {
      aliased += (aliased.empty() ? "" : ", ") + terms[perm(j)].name(factors);
    }
    throw DoeError("rank deficient model: rank " + std::to_string(qr.rank()) + " < " +
                   std::to_string(p) + " terms; not estimable from these runs: " + aliased);
  }
  FitResult r;
  r.factors = factors;
  r.response = response;
  r.terms = terms;
  r.n = n;
  r.coefficients = qr.solve(y);
  const Eigen::VectorXd resid = y - xm * r.coefficients;
  r.sse = resid.squaredNorm();
  r.sst = sst;
  r.df_residual = n - p;
  r.mse = r.sse / r.df_residual;

  // (X^T X)^-1 = P R^-1 R^-T P^T from the pivoted QR.
  const Eigen::MatrixXd rr = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd rinv =
      rr.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd cov_perm = rinv * rinv.transpose();
  const auto perm = qr.colsPermutation();
  const Eigen::MatrixXd cov = perm * cov_perm * perm.transpose();
  r.std_errors = (r.mse * cov.diagonal()).array().sqrt();
  r.t_values = r.coefficients.array() / r.std_errors.array();
  r.p_values.resize(p);
  for (int j = 0; j < p; ++j) r.p_values(j) = tTwoSidedP(r.t_values(j), r.df_residual);

  // Leverages for PRESS: h_ii = || Q_thin(i, :) ||^2.
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
  r.press = 0.0;
  for (int i = 0; i < n; ++i) {
    const double h = q.row(i).squaredNorm();
    const double e = resid(i) / (1.0 - h);
    r.press += e * e;
  }
  const bool has_intercept = terms.front().isIntercept();
  const int df_model = p - (has_intercept ? 1 : 0);
  r.r2 = 1.0 - r.sse / sst;
  r.r2_adj = 1.0 - (r.sse / r.df_residual) / (sst / (n - 1));
  r.r2_pred = 1.0 - r.press / sst;

  AnovaRow model{"model", sst - r.sse, df_model, 0, 0, 0};
  model.ms = model.ss / df_model;
  model.f = model.ms / r.mse;
  model.p = fTailP(model.f, df_model, r.df_residual);
  r.anova.push_back(model);
  for (int j = 0; j < p; ++j) {
    if (terms[j].isIntercept()) continue;
    std::vector<Term> reduced;
    for (int k = 0; k < p; ++k) {
      if (k != j) reduced.push_back(terms[k]);
    }
    AnovaRow t;
    t.source = terms[j].name(factors);
    t.ss = residualSS(modelMatrix(x, reduced), y) - r.sse;
    t.df = 1;
    t.ms = t.ss;
    t.f = t.ms / r.mse;
    t.p = fTailP(t.f, 1, r.df_residual);
    r.anova.push_back(t);
  }
  r.anova.push_back(AnovaRow{"residual", r.sse, r.df_residual, r.mse, kNaN, kNaN});
  double ss_pe = 0.0;
  int df_pe = 0;
  pureError(x, y, ss_pe, df_pe);
  const int df_lof = r.df_residual - df_pe;
  if (df_pe > 0 && df_lof > 0) {
    AnovaRow lof{"lack_of_fit", r.sse - ss_pe, df_lof, (r.sse - ss_pe) / df_lof, 0, 0};
    const double ms_pe = ss_pe / df_pe;
    lof.f = ms_pe > 0 ? lof.ms / ms_pe : kNaN;
    lof.p = fTailP(lof.f, df_lof, df_pe);
    r.anova.push_back(lof);
    r.anova.push_back(AnovaRow{"pure_error", ss_pe, df_pe, ms_pe, kNaN, kNaN});
  }
  r.anova.push_back(AnovaRow{"total", sst, n - 1, kNaN, kNaN, kNaN});
  return r;
}

FitResult pruneModel(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, FitResult fit,
                     double alpha, bool hierarchy) {
  std::vector<std::string> removed;
  for (;;) {
    int worst = -1;
    double worst_p = alpha;
    for (size_t j = 0; j < fit.terms.size(); ++j) {
      if (fit.terms[j].isIntercept()) continue;
      if (hierarchy) {
        bool needed = false;
        for (const auto& other : fit.terms) needed = needed || other.contains(fit.terms[j]);
        if (needed) continue;
      }
      const double pj = fit.p_values(static_cast<Eigen::Index>(j));
      if (std::isfinite(pj) && pj > worst_p) {
        worst_p = pj;
        worst = static_cast<int>(j);
      }
    }
    if (worst < 0) break;
    removed.push_back(fit.terms[worst].name(fit.factors));
    std::vector<Term> keep = fit.terms;
    keep.erase(keep.begin() + worst);
    fit = fitModel(x, y, keep, fit.factors, fit.response);
  }
  fit.removed = removed;
  return fit;
}

}  // namespace doe
}  // namespace agri_machine_stack
