#include "agri_machine_stack/doe/fitted_model.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

namespace agri_machine_stack {
namespace doe {

size_t FittedModel::factorIndex(const std::string& name) const {
  for (size_t i = 0; i < factors.size(); ++i) {
    if (factors[i] == name) return i;
  }
  throw DoeError("model of \"" + response + "\" has no factor \"" + name + "\"");
}

double FittedModel::predictReal(const double* x) const {
  std::vector<double> u(x, x + factors.size());
  if (coded) {
    for (size_t i = 0; i < u.size(); ++i) u[i] = ranges[i].toCoded(u[i]);
  }
  double v = 0.0;
  for (size_t j = 0; j < terms.size(); ++j) v += coefficients[j] * terms[j].evaluate(u.data());
  return v;
}

bool FittedModel::insideRegion(const double* x, double tol) const {
  for (size_t i = 0; i < factors.size(); ++i) {
    const double span = region_hi[i] - region_lo[i];
    if (x[i] < region_lo[i] - tol * span || x[i] > region_hi[i] + tol * span) return false;
  }
  return true;
}

FittedModel makeFittedModel(const FitResult& fit, const Eigen::MatrixXd& x,
                            const Eigen::VectorXd& y, const std::vector<Factor>& ranges) {
  FittedModel m;
  m.response = fit.response;
  m.factors = fit.factors;
  m.coded = !ranges.empty();
  m.ranges = ranges;
  if (m.coded && ranges.size() != fit.factors.size()) {
    throw DoeError("--ranges must give every factor (" + std::to_string(fit.factors.size()) + ")");
  }
  for (size_t i = 0; i < fit.factors.size(); ++i) {
    double lo = x.col(i).minCoeff(), hi = x.col(i).maxCoeff();
    if (m.coded) {
      lo = ranges[i].toReal(lo);
      hi = ranges[i].toReal(hi);
    }
    m.region_lo.push_back(lo);
    m.region_hi.push_back(hi);
  }
  m.terms = fit.terms;
  m.coefficients.assign(fit.coefficients.data(), fit.coefficients.data() + fit.coefficients.size());
  m.response_min = y.minCoeff();
  m.response_max = y.maxCoeff();
  m.r2 = fit.r2;
  m.r2_adj = fit.r2_adj;
  m.r2_pred = fit.r2_pred;
  return m;
}

void saveFittedModel(const FittedModel& m, const std::string& path) {
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << YAML::BeginMap;
  e << YAML::Comment("agri_machine_stack fitted response model (agri doe fit --export)");
  e << YAML::Key << "response" << YAML::Value << m.response;
  e << YAML::Key << "coded" << YAML::Value << m.coded;
  e << YAML::Key << "factors" << YAML::Value << YAML::BeginSeq;
  for (size_t i = 0; i < m.factors.size(); ++i) {
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.factors[i];
    if (m.coded) {
      e << YAML::Key << "low" << YAML::Value << m.ranges[i].low;
      e << YAML::Key << "high" << YAML::Value << m.ranges[i].high;
    }
    e << YAML::Key << "region" << YAML::Value << YAML::Flow << YAML::BeginSeq << m.region_lo[i]
      << m.region_hi[i] << YAML::EndSeq;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "terms" << YAML::Value << YAML::BeginMap;
  for (size_t j = 0; j < m.terms.size(); ++j) {
    e << YAML::Key << m.terms[j].name(m.factors) << YAML::Value << m.coefficients[j];
  }
  e << YAML::EndMap;
  e << YAML::Key << "response_range" << YAML::Value << YAML::Flow << YAML::BeginSeq
    << m.response_min << m.response_max << YAML::EndSeq;
  e << YAML::Key << "r2" << YAML::Value << m.r2;
  e << YAML::Key << "r2_adj" << YAML::Value << m.r2_adj;
  e << YAML::Key << "r2_pred" << YAML::Value << m.r2_pred;
  e << YAML::EndMap;
  std::ofstream f(path);
  if (!f) throw DoeError(path + ": cannot write");
  f << e.c_str() << "\n";
}

FittedModel loadFittedModel(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& ex) {
    throw DoeError(path + ": " + ex.what());
  }
  auto need = [&](const YAML::Node& node, const char* key) {
    if (!node[key]) throw DoeError(path + ": missing key \"" + key + "\"");
    return node[key];
  };
  FittedModel m;
  try {
    m.response = need(n, "response").as<std::string>();
    m.coded = need(n, "coded").as<bool>();
    for (const auto& f : need(n, "factors")) {
      m.factors.push_back(need(f, "name").as<std::string>());
      const auto region = need(f, "region");
      if (!region.IsSequence() || region.size() != 2) {
        throw DoeError(path + ": factor \"" + m.factors.back() + "\": region must be [lo, hi]");
      }
      m.region_lo.push_back(region[0].as<double>());
      m.region_hi.push_back(region[1].as<double>());
      if (m.coded) {
        Factor r;
        r.name = m.factors.back();
        r.low = need(f, "low").as<double>();
        r.high = need(f, "high").as<double>();
        if (!(r.low < r.high)) throw DoeError(path + ": factor \"" + r.name + "\": low >= high");
        m.ranges.push_back(r);
      }
    }
    std::string spec;
    std::vector<double> coefs;
    for (const auto& t : need(n, "terms")) {
      spec += (spec.empty() ? "" : ",") + t.first.as<std::string>();
      coefs.push_back(t.second.as<double>());
    }
    m.terms = parseTerms("-intercept," + spec, m.factors);
    m.coefficients = coefs;
    const auto rr = need(n, "response_range");
    m.response_min = rr[0].as<double>();
    m.response_max = rr[1].as<double>();
    m.r2 = n["r2"] ? n["r2"].as<double>() : 0.0;
    m.r2_adj = n["r2_adj"] ? n["r2_adj"].as<double>() : 0.0;
    m.r2_pred = n["r2_pred"] ? n["r2_pred"].as<double>() : 0.0;
  } catch (const YAML::Exception& ex) {
    throw DoeError(path + ": " + ex.what());
  }
  for (double c : m.coefficients) {
    if (!std::isfinite(c)) throw DoeError(path + ": a coefficient is not finite");
  }
  return m;
}

}  // namespace doe
}  // namespace agri_machine_stack
