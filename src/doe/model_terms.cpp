#include "agri_machine_stack/doe/model_terms.hpp"

#include <cmath>
#include <sstream>

namespace agri_machine_stack {
namespace doe {

bool Term::isIntercept() const { return order() == 0; }

int Term::order() const {
  int o = 0;
  for (int p : powers) o += p;
  return o;
}

bool Term::contains(const Term& other) const {
  if (other.powers.size() != powers.size() || other == *this) return false;
  for (size_t i = 0; i < powers.size(); ++i) {
    if (other.powers[i] > powers[i]) return false;
  }
  return !other.isIntercept();
}

std::string Term::name(const std::vector<std::string>& factors) const {
  if (isIntercept()) return "intercept";
  std::string s;
  for (size_t i = 0; i < powers.size(); ++i) {
    if (powers[i] == 0) continue;
    if (!s.empty()) s += "*";
    s += factors[i];
    if (powers[i] > 1) s += "^" + std::to_string(powers[i]);
  }
  return s;
}

double Term::evaluate(const double* x) const {
  double v = 1.0;
  for (size_t i = 0; i < powers.size(); ++i) {
    for (int p = 0; p < powers[i]; ++p) v *= x[i];
  }
  return v;
}

std::vector<Term> standardTerms(size_t k, ModelKind kind) {
  std::vector<Term> t;
  t.push_back(Term{std::vector<int>(k, 0)});
  for (size_t i = 0; i < k; ++i) {
    Term a{std::vector<int>(k, 0)};
    a.powers[i] = 1;
    t.push_back(a);
  }
  if (kind == ModelKind::kLinear) return t;
  for (size_t i = 0; i < k; ++i) {
    for (size_t j = i + 1; j < k; ++j) {
      Term a{std::vector<int>(k, 0)};
      a.powers[i] = a.powers[j] = 1;
      t.push_back(a);
    }
  }
  if (kind == ModelKind::kInteraction) return t;
  for (size_t i = 0; i < k; ++i) {
    Term a{std::vector<int>(k, 0)};
    a.powers[i] = 2;
    t.push_back(a);
  }
  return t;
}

ModelKind parseModelKind(const std::string& s) {
  if (s == "linear") return ModelKind::kLinear;
  if (s == "interaction" || s == "2fi") return ModelKind::kInteraction;
  if (s == "quadratic") return ModelKind::kQuadratic;
  throw DoeError("--model must be linear, interaction or quadratic, got \"" + s + "\"");
}

std::vector<Term> parseTerms(const std::string& spec, const std::vector<std::string>& factors) {
  std::vector<Term> out;
  const size_t k = factors.size();
  bool intercept = true;
  std::stringstream ss(spec);
  std::string item;
  auto factorIndex = [&](const std::string& name) -> size_t {
    for (size_t i = 0; i < k; ++i) {
      if (factors[i] == name) return i;
    }
    throw DoeError("term uses \"" + name + "\", which is not a factor");
  };
  while (std::getline(ss, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (item.empty()) continue;
    if (item == "intercept") {
      for (const auto& o : out) {
        if (o.isIntercept()) throw DoeError("term \"intercept\" is listed twice");
      }
      out.push_back(Term{std::vector<int>(k, 0)});
      intercept = false;  // placed where listed
      continue;
    }
    if (item == "-intercept") {
      intercept = false;
      continue;
    }
    Term t{std::vector<int>(k, 0)};
    std::stringstream fs(item);
    std::string f;
    while (std::getline(fs, f, '*')) {
      int power = 1;
      const auto caret = f.find('^');
      if (caret != std::string::npos) {
        try {
          power = std::stoi(f.substr(caret + 1));
        } catch (const std::exception&) {
          throw DoeError("malformed term \"" + item + "\"");
        }
        if (power < 1 || power > 4) throw DoeError("term \"" + item + "\": power must be 1..4");
        f = f.substr(0, caret);
      }
      t.powers[factorIndex(f)] += power;
    }
    for (const auto& o : out) {
      if (o == t) throw DoeError("term \"" + item + "\" is listed twice");
    }
    out.push_back(t);
  }
  if (intercept) out.insert(out.begin(), Term{std::vector<int>(k, 0)});
  if (out.empty()) throw DoeError("no model terms in \"" + spec + "\"");
  return out;
}

}  // namespace doe
}  // namespace agri_machine_stack
