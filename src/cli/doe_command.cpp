// `agri doe design | fit | anova | optimize`: the Design-Expert workflow of Wei et al. 2024 §4.2.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "agri_machine_stack/cli/commands.hpp"
#include "agri_machine_stack/cli/doe_report.hpp"
#include "agri_machine_stack/doe/categorical_anova.hpp"
#include "agri_machine_stack/doe/designs.hpp"
#include "agri_machine_stack/doe/desirability.hpp"
#include "agri_machine_stack/doe/fitted_model.hpp"
#include "agri_machine_stack/io/csv_table.hpp"
#include "agri_machine_stack/io/package_paths.hpp"
#include "agri_machine_stack/io/run_program.hpp"

namespace agri_machine_stack {
namespace cli {
namespace {

std::vector<std::string> splitList(const std::string& s, char sep = ',') {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

void writeOut(const std::string& text, const std::string& path) {
  if (path.empty() || path == "-") {
    std::cout << text;
    return;
  }
  std::ofstream f(path);
  if (!f) throw doe::DoeError(path + ": cannot write");
  f << text;
}

// ---------------------------------------------------------------------------- design
struct DesignOptions {
  std::string type, factors, alpha = "rotatable", array = "L9", out;
  int centre = -1, levels = 2;
  bool half = false;
  long seed = -1;
};

void runDesign(const DesignOptions& o) {
  const auto factors = doe::parseFactors(o.factors);
  const int k = static_cast<int>(factors.size());
  doe::Design d;
  if (o.type == "bbd") {
    d = doe::boxBehnken(k, o.centre < 0 ? 5 : o.centre);
  } else if (o.type == "ccd") {
    doe::CcdAlpha a = doe::CcdAlpha::kGiven;
    double gamma = 0.0;
    if (o.alpha == "rotatable")
      a = doe::CcdAlpha::kRotatable;
    else if (o.alpha == "face")
      a = doe::CcdAlpha::kFaceCentred;
    else if (!io::parseNumber(o.alpha, gamma)) {
      throw doe::DoeError("--alpha must be rotatable, face or a number, got \"" + o.alpha + "\"");
    }
    d = doe::centralComposite(k, a, gamma, o.half, o.centre < 0 ? 5 : o.centre);
  } else if (o.type == "ff") {
    d = doe::fullFactorial(k, o.levels);
  } else {
    d = doe::orthogonalArray(o.array);
    if (k > d.coded.cols()) {
      throw doe::DoeError(o.array + " has " + std::to_string(d.coded.cols()) + " columns, " +
                          std::to_string(k) + " factors given");
    }
  }
  if (o.seed >= 0) doe::randomiseOrder(d, static_cast<uint64_t>(o.seed));
  std::ostringstream s;
  s << "run,std_order";
  for (const auto& f : factors) s << "," << f.name;
  for (const auto& f : factors) s << "," << f.name << "_coded";
  s << "\n";
  for (size_t r = 0; r < d.order.size(); ++r) {
    const int i = d.order[r];
    s << r + 1 << "," << i + 1;
    for (int j = 0; j < k; ++j) s << "," << factors[j].toReal(d.coded(i, j));
    for (int j = 0; j < k; ++j) s << "," << d.coded(i, j);
    s << "\n";
  }
  writeOut(s.str(), o.out);
}

// ---------------------------------------------------------------------------- fit
struct FitOptions {
  std::string csv, response, factors, model = "quadratic", terms, coded_ranges, exp, plots, report;
  double prune = -1.0;
  bool hierarchy = false, json = false;
};

std::vector<std::string> defaultFactors(const io::CsvTable& t, const std::string& response) {
  std::vector<std::string> f;
  for (const auto& h : t.header) {
    if (h != response && h != "run" && h != "order" && h != "std_order" && h != "status" &&
        h != "error" && (h.size() < 6 || h.substr(h.size() - 6) != "_coded")) {
      f.push_back(h);
    }
  }
  return f;
}

void loadData(const io::CsvTable& t, const std::vector<std::string>& factors,
              const std::string& response, Eigen::MatrixXd& x, Eigen::VectorXd& y) {
  x.resize(static_cast<Eigen::Index>(t.rows.size()), static_cast<Eigen::Index>(factors.size()));
  for (size_t c = 0; c < factors.size(); ++c) {
    const auto v = t.numbers(factors[c]);
    for (size_t i = 0; i < v.size(); ++i) x(i, c) = v[i];
  }
  const auto yv = t.numbers(response);
  y = Eigen::Map<const Eigen::VectorXd>(yv.data(), static_cast<Eigen::Index>(yv.size()));
}

/// Rows of a sweep's responses CSV whose status is not ok are left out, and said so.
io::CsvTable okRows(io::CsvTable t) {
  if (!t.hasColumn("status")) return t;
  const size_t c = t.column("status");
  io::CsvTable kept = t;
  kept.rows.clear();
  kept.lines.clear();
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][c] == "ok") {
      kept.rows.push_back(t.rows[r]);
      kept.lines.push_back(t.lines[r]);
    } else {
      std::cerr << "agri doe: " << t.source << ":" << t.lines[r] << ": left out (status "
                << t.rows[r][c] << ")\n";
    }
  }
  return kept;
}

void runFit(const FitOptions& o) {
  const io::CsvTable t = okRows(io::readCsv(o.csv));
  t.column(o.response);
  const auto factors = o.factors.empty() ? defaultFactors(t, o.response) : splitList(o.factors);
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  loadData(t, factors, o.response, x, y);
  std::vector<doe::Factor> ranges;
  if (!o.coded_ranges.empty()) {
    const auto given = doe::parseFactors(o.coded_ranges);
    for (const auto& f : factors) {
      bool found = false;
      for (const auto& g : given) {
        if (g.name == f) {
          ranges.push_back(g);
          found = true;
        }
      }
      if (!found) throw doe::DoeError("--coded-ranges gives no range for factor \"" + f + "\"");
    }
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      for (Eigen::Index c = 0; c < x.cols(); ++c) {
        if (std::abs(x(i, c)) > 3.0) {
          std::ostringstream ss;
          ss << o.csv << ":" << t.lines[i] << ": column \"" << factors[c] << "\" = " << x(i, c)
             << " lies outside the coded design box [-3, 3]";
          throw doe::DoeError(ss.str());
        }
      }
    }
  }
  const auto terms = o.terms.empty()
                         ? doe::standardTerms(factors.size(), doe::parseModelKind(o.model))
                         : doe::parseTerms(o.terms, factors);
  doe::FitResult fit = doe::fitModel(x, y, terms, factors, o.response);
  if (o.prune > 0.0) fit = doe::pruneModel(x, y, fit, o.prune, o.hierarchy);
  const std::string label = o.terms.empty() ? o.model : "custom";
  if (!o.exp.empty()) doe::saveFittedModel(doe::makeFittedModel(fit, x, y, ranges), o.exp);
  if (!o.plots.empty()) {
    const std::string model_json = o.plots + "/" + o.response + "_model.json";
    std::error_code ec;
    std::filesystem::create_directories(o.plots, ec);
    if (ec)
      throw doe::DoeError("--plots " + o.plots + ": cannot create the folder (" + ec.message() +
                          ")");
    nlohmann::json j = fitJson(fit);
    j["region_lo"] = std::vector<double>();
    j["region_hi"] = std::vector<double>();
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      j["region_lo"].push_back(x.col(c).minCoeff());
      j["region_hi"].push_back(x.col(c).maxCoeff());
    }
    writeOut(j.dump(2), model_json);
    const std::vector<std::string> cmd{
        "/usr/bin/python3", io::packageShareDir() + "/scripts/doe_plots.py", model_json, o.plots};
    if (io::runProgram(cmd) != 0)
      throw doe::DoeError("plotting failed: /usr/bin/python3 scripts/doe_plots.py " + model_json +
                          " " + o.plots);
  }
  const std::string md = fitMarkdown(fit, label);
  if (!o.report.empty()) writeOut(md, o.report);
  if (o.json) {
    std::cout << fitJson(fit).dump(2) << "\n";
  } else {
    std::cout << md;
  }
}

// ---------------------------------------------------------------------------- anova
struct AnovaOptions {
  std::string csv, response, categorical, interactions;
  bool json = false;
};

void runAnova(const AnovaOptions& o) {
  const io::CsvTable t = io::readCsv(o.csv);
  const auto names = splitList(o.categorical);
  if (names.empty()) throw doe::DoeError("--categorical needs at least one column");
  std::vector<std::vector<std::string>> levels;
  for (const auto& n : names) {
    const size_t c = t.column(n);
    std::vector<std::string> col;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      if (t.rows[r][c].empty()) {
        throw doe::DoeError(o.csv + ":" + std::to_string(t.lines[r]) + ": column \"" + n +
                            "\" is empty");
      }
      col.push_back(t.rows[r][c]);
    }
    levels.push_back(col);
  }
  std::vector<std::pair<size_t, size_t>> inter;
  for (const auto& ia : splitList(o.interactions)) {
    const auto parts = splitList(ia, '*');
    if (parts.size() != 2) throw doe::DoeError("--interactions: \"" + ia + "\" must read A*B");
    size_t a = names.size(), b = names.size();
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == parts[0]) a = i;
      if (names[i] == parts[1]) b = i;
    }
    if (a == names.size() || b == names.size()) {
      throw doe::DoeError("--interactions: \"" + ia + "\" uses a factor not in --categorical");
    }
    inter.emplace_back(a, b);
  }
  const auto res = doe::categoricalAnova(names, levels, t.numbers(o.response), inter);
  if (o.json) {
    std::cout << nlohmann::json{{"response", o.response}, {"anova", anovaJson(res.rows)}}.dump(2)
              << "\n";
  } else {
    std::cout << "# " << o.response << ": ANOVA on categorical factors\n\n"
              << anovaMarkdown(res.rows);
  }
}

// ---------------------------------------------------------------------------- optimize
struct OptimizeOptions {
  std::vector<std::string> goals, fixes;
  int starts = 40, keep = 5;
  long seed = 1;
  bool json = false;
};

void runOptimize(const OptimizeOptions& o) {
  std::vector<doe::FittedModel> models;
  std::vector<doe::ResponseGoal> goals;
  for (const auto& spec : o.goals) {
    const auto p = splitList(spec, ':');
    if (p.size() < 2)
      throw doe::DoeError("--goal \"" + spec + "\" must read FILE:GOAL[:LOW:HIGH[:TARGET]]");
    models.push_back(doe::loadFittedModel(p[0]));
    doe::ResponseGoal g;
    g.name = models.back().response;
    g.goal = doe::parseGoal(p[1]);
    g.low = models.back().response_min;
    g.high = models.back().response_max;
    if (p.size() >= 4 && (!io::parseNumber(p[2], g.low) || !io::parseNumber(p[3], g.high))) {
      throw doe::DoeError("--goal \"" + spec + "\": LOW and HIGH must be numbers");
    }
    if (g.goal == doe::Goal::kTarget && (p.size() < 5 || !io::parseNumber(p[4], g.target))) {
      throw doe::DoeError("--goal \"" + spec +
                          "\": a target goal needs FILE:target:LOW:HIGH:TARGET");
    }
    goals.push_back(g);
  }
  if (models.empty()) throw doe::DoeError("give at least one --goal");
  const auto& first = models.front();
  for (const auto& m : models) {
    if (m.factors != first.factors) {
      throw doe::DoeError("models \"" + first.response + "\" and \"" + m.response +
                          "\" have different factors");
    }
  }
  std::vector<double> lo = first.region_lo, hi = first.region_hi;
  for (const auto& m : models) {
    for (size_t j = 0; j < lo.size(); ++j) {
      lo[j] = std::max(lo[j], m.region_lo[j]);
      hi[j] = std::min(hi[j], m.region_hi[j]);
    }
  }
  for (const auto& fx : o.fixes) {
    const auto eq = fx.find('=');
    double v = 0.0;
    if (eq == std::string::npos || !io::parseNumber(fx.substr(eq + 1), v)) {
      throw doe::DoeError("--fix \"" + fx + "\" must read FACTOR=VALUE");
    }
    const size_t j = first.factorIndex(fx.substr(0, eq));
    if (v < first.region_lo[j] || v > first.region_hi[j]) {
      std::ostringstream ss;
      ss << "--fix " << fx << ": outside the fitted region [" << first.region_lo[j] << ", "
         << first.region_hi[j] << "]";
      throw doe::DoeError(ss.str());
    }
    const double eps = 1e-9 * std::max(1.0, std::abs(v));
    lo[j] = v - eps;
    hi[j] = v + eps;
  }
  std::vector<doe::Predictor> preds;
  for (const auto& m : models) {
    preds.push_back([&m](const double* x) { return m.predictReal(x); });
  }
  doe::OptimiseOptions opt;
  opt.starts = o.starts;
  opt.keep = o.keep;
  opt.seed = static_cast<uint64_t>(o.seed);
  const auto optima = doe::optimiseDesirability(preds, goals, lo, hi, opt);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& op : optima) {
    nlohmann::json f = nlohmann::json::object(), r = nlohmann::json::object();
    for (size_t j = 0; j < first.factors.size(); ++j) f[first.factors[j]] = op.x[j];
    for (size_t i = 0; i < goals.size(); ++i) r[goals[i].name] = op.responses[i];
    out.push_back({{"factors", f}, {"responses", r}, {"desirability", op.desirability}});
  }
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "# Desirability optima (" << o.starts << " starts, seed " << o.seed << ")\n\n| #";
  for (const auto& f : first.factors) std::cout << " | " << f;
  for (const auto& g : goals) std::cout << " | " << g.name;
  std::cout << " | D |\n|---";
  for (size_t i = 0; i < first.factors.size() + goals.size() + 1; ++i) std::cout << "|---:";
  std::cout << "|\n";
  for (size_t k = 0; k < optima.size(); ++k) {
    std::cout << "| " << k + 1;
    for (double v : optima[k].x) std::cout << " | " << v;
    for (double v : optima[k].responses) std::cout << " | " << v;
    std::cout << " | " << optima[k].desirability << " |\n";
  }
}

}  // namespace

void addDoeCommand(CLI::App& app) {
  CLI::App* doe = app.add_subcommand("doe", "experiment design, response surfaces, optima");
  doe->require_subcommand(1);

  auto d = std::make_shared<DesignOptions>();
  CLI::App* ds = doe->add_subcommand("design", "write a run sheet (CSV)");
  ds->add_option("--type", d->type, "bbd | ccd | ff | oa")
      ->required()
      ->check(CLI::IsMember({"bbd", "ccd", "ff", "oa"}));
  ds->add_option("--factors", d->factors, "NAME=LOW:HIGH,... (real values of coded -1 and +1)")
      ->required();
  ds->add_option("--centre", d->centre, "centre runs (bbd, ccd; default 5)");
  ds->add_option("--alpha", d->alpha, "ccd: rotatable | face | a number");
  ds->add_flag("--half", d->half, "ccd: half-fraction factorial part");
  ds->add_option("--levels", d->levels, "ff: 2 or 3");
  ds->add_option("--array", d->array, "oa: L9 | L27");
  ds->add_option("--seed", d->seed, "randomise the run order with this seed");
  ds->add_option("--out", d->out, "output CSV (default: stdout)");
  ds->callback([d]() { runDesign(*d); });

  auto f = std::make_shared<FitOptions>();
  CLI::App* fs = doe->add_subcommand("fit", "least-squares model, ANOVA, pruning");
  fs->add_option("csv", f->csv, "runs CSV with a header")->required()->check(CLI::ExistingFile);
  fs->add_option("--response", f->response, "response column")->required();
  fs->add_option("--factors", f->factors,
                 "factor columns (default: all but the response, run, std_order)");
  auto* model = fs->add_option("--model", f->model, "linear | interaction | quadratic");
  fs->add_option("--terms", f->terms, "explicit terms, e.g. \"x1,x2,x1*x2,x1^2\"")->excludes(model);
  fs->add_option("--prune", f->prune, "backward elimination of terms with p > alpha");
  fs->add_flag("--hierarchy", f->hierarchy, "keep terms that a remaining term contains");
  fs->add_option("--coded-ranges", f->coded_ranges,
                 "the CSV is coded: NAME=LOW:HIGH real range of -1..+1");
  fs->add_option("--export", f->exp, "write the model as YAML (for optimize and the advisor)");
  fs->add_option("--plots", f->plots, "write contour PNGs for each factor pair into this folder");
  fs->add_option("--report", f->report, "also write the Markdown report to this file");
  fs->add_flag("--json", f->json, "print JSON");
  fs->callback([f]() { runFit(*f); });

  auto a = std::make_shared<AnovaOptions>();
  CLI::App* as = doe->add_subcommand("anova", "ANOVA on categorical factors (orthogonal arrays)");
  as->add_option("csv", a->csv, "runs CSV")->required()->check(CLI::ExistingFile);
  as->add_option("--response", a->response, "response column")->required();
  as->add_option("--categorical", a->categorical, "factor columns A,B,C")->required();
  as->add_option("--interactions", a->interactions, "e.g. B*C,A*B");
  as->add_flag("--json", a->json, "print JSON");
  as->callback([a]() { runAnova(*a); });

  auto op = std::make_shared<OptimizeOptions>();
  CLI::App* os = doe->add_subcommand("optimize", "Derringer-Suich desirability optimum");
  os->add_option("--goal", op->goals, "MODEL.yaml:max|min|target|range[:LOW:HIGH[:TARGET]]")
      ->required();
  os->add_option("--fix", op->fixes, "hold a factor: NAME=VALUE (real units)");
  os->add_option("--starts", op->starts, "random starts (default 40)");
  os->add_option("--seed", op->seed, "RNG seed (default 1)");
  os->add_option("--keep", op->keep, "distinct optima to report (default 5)");
  os->add_flag("--json", op->json, "print JSON");
  os->callback([op]() { runOptimize(*op); });

  addSweepCommands(app, *doe);
}

}  // namespace cli
}  // namespace agri_machine_stack
