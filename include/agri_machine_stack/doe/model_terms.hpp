// Terms of a polynomial response-surface model: intercept, x_i, x_i*x_j, x_i^2 (and any
// product of powers). Names follow the factor (CSV column) names. ROS-free.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace agri_machine_stack {
namespace doe {

class DoeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Term {
  std::vector<int> powers;  ///< one exponent per factor; all zero = intercept

  bool isIntercept() const;
  int order() const;  ///< total degree
  /// true when `other` is a lower-order part of this term (x1 in x1*x2 or x1^2).
  bool contains(const Term& other) const;
  std::string name(const std::vector<std::string>& factors) const;
  double evaluate(const double* x) const;
  bool operator==(const Term& o) const { return powers == o.powers; }
};

enum class ModelKind { kLinear, kInteraction, kQuadratic };

/// Intercept first, then linear, two-factor interactions (x1*x2 ...), squares.
std::vector<Term> standardTerms(size_t k, ModelKind kind);
ModelKind parseModelKind(const std::string& s);  ///< linear | interaction | quadratic

/// Parses "x1,x2,x1*x2,x1^2" (intercept added first unless "-intercept" is listed);
/// throws DoeError naming an unknown factor or a malformed term.
std::vector<Term> parseTerms(const std::string& spec, const std::vector<std::string>& factors);

}  // namespace doe
}  // namespace agri_machine_stack
