// The CmdStan CSV writer against the format's documentation: tests/data/cmdstan/
// bernoulli_output_1.csv is a sampler output file written by hand from the CmdStan guide's
// "Stan CSV File Format" appendix (its bernoulli example: argument comments, header row,
// adaptation comments, draws, timing). One checker, written from what the readers do (ArviZ's
// from_cmdstan, CmdStanPy's scan_sampler_csv, CmdStanR's read_csv_metadata), must accept that
// file and ours alike, and ours must have the documented file's comment structure: the same
// keys at the same depths in the same order. Python is not needed.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <QTemporaryDir>
#include <QtTest>

#include "io/cmdstan_csv.h"

namespace bps {
namespace {

struct ConfigEntry {
  std::string value;
  int depth = 0;  // CmdStan indents sub-arguments by two spaces per level
};

// A Stan CSV file split as the readers split it.
struct StanCsv {
  std::vector<std::string> initial_comments;  // before the header row
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // every data row, in order
  std::vector<std::string> inner_comments;    // after the header, before the last row
  std::vector<std::string> final_comments;    // after the last row
  // "key = value" lines of the initial comments, "(Default)" dropped, in order.
  std::vector<std::pair<std::string, ConfigEntry>> config;
  // The initial comments' bare words ("sample", "random") with their depth.
  std::vector<std::pair<std::string, int>> sections;

  std::string Value(const std::string& key) const {
    for (const auto& [name, entry] : config) {
      if (name == key) return entry.value;
    }
    return "";
  }
};

std::string Trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> Split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.push_back("");
  return fields;
}

StanCsv ReadStanCsv(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path);
  StanCsv csv;
  std::vector<std::string> pending;  // comments since the last data row
  std::string line;
  while (std::getline(file, line)) {
    if (csv.header.empty()) {
      if (line.rfind('#', 0) == 0) {
        csv.initial_comments.push_back(line);
      } else {
        csv.header = Split(line, ',');
      }
    } else if (line.rfind('#', 0) == 0) {
      pending.push_back(line);
    } else if (!Trim(line).empty()) {
      csv.inner_comments.insert(csv.inner_comments.end(), pending.begin(), pending.end());
      pending.clear();
      csv.rows.push_back(Split(line, ','));
    }
  }
  csv.final_comments = pending;
  for (const std::string& comment : csv.initial_comments) {
    std::string text = comment.substr(1);
    const int spaces = static_cast<int>(text.find_first_not_of(' '));
    const int depth = spaces < 1 ? 0 : (spaces - 1) / 2;
    const auto defaulted = text.find("(Default)");
    if (defaulted != std::string::npos) text.erase(defaulted);
    const std::vector<std::string> key_value = Split(text, '=');
    if (key_value.size() == 2) {  // CmdStanPy's rule: exactly one '='
      csv.config.push_back({Trim(key_value[0]), {Trim(key_value[1]), depth}});
    } else if (key_value.size() == 1 && !Trim(text).empty()) {
      csv.sections.push_back({Trim(text), depth});
    }
  }
  return csv;
}

bool IsNumber(const std::string& field) {
  if (field.empty()) return false;
  char* end = nullptr;
  std::strtod(field.c_str(), &end);
  return *end == '\0';
}

// A parameter column: an identifier, optionally with ".N" indices (CmdStan's container
// elements), as ArviZ and CmdStanPy split it.
bool IsParameterColumn(const std::string& name) {
  const std::vector<std::string> parts = Split(name, '.');
  if (parts.empty() || parts[0].empty() || !std::isalpha(static_cast<unsigned char>(parts[0][0]))) {
    return false;
  }
  for (const char c : parts[0]) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  for (std::size_t k = 1; k < parts.size(); ++k) {
    if (parts[k].empty() || parts[k].find_first_not_of("0123456789") != std::string::npos) {
      return false;
    }
  }
  return name.size() < 2 || name.compare(name.size() - 2, 2, "__") != 0;
}

// The "Elapsed Time" figure tagged `tag` ("(Sampling)"), parsed as CmdStanR does; NaN if none.
double ElapsedSeconds(const StanCsv& csv, const std::string& tag) {
  for (const std::string& comment : csv.final_comments) {
    if (comment.find(tag) == std::string::npos) continue;
    std::string text = comment.substr(1);
    const auto label = text.find("Elapsed Time:");
    if (label != std::string::npos) text.erase(label, 13);
    text.erase(text.find("seconds"));
    return IsNumber(Trim(text)) ? std::strtod(Trim(text).c_str(), nullptr)
                                : std::numeric_limits<double>::quiet_NaN();
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Everything a reader of a sampler file relies on.
void CheckLayout(const StanCsv& csv) {
  QVERIFY(!csv.initial_comments.empty());
  for (const char* key : {"model", "method", "num_samples", "num_warmup", "save_warmup", "thin",
                          "algorithm", "metric", "id", "seed"}) {
    QVERIFY2(!csv.Value(key).empty(), key);
  }
  QCOMPARE(csv.Value("method"), std::string("sample"));
  // Columns: lp__ first, then the sampler columns (each ending in "__"), then parameters.
  QVERIFY(!csv.header.empty());
  QCOMPARE(csv.header.front(), std::string("lp__"));
  std::size_t k = 1;
  while (k < csv.header.size() && csv.header[k].size() > 2 &&
         csv.header[k].compare(csv.header[k].size() - 2, 2, "__") == 0) {
    ++k;
  }
  QVERIFY2(k < csv.header.size(), "no parameter column");
  for (; k < csv.header.size(); ++k) QVERIFY2(IsParameterColumn(csv.header[k]), csv.header[k].c_str());
  // One row per saved draw, every field a number; no row starts with a letter (CmdStanR reads
  // the metadata as the lines matching ^[#a-zA-Z], so such a row would pass for a header).
  const int warmup = std::stoi(csv.Value("save_warmup")) != 0 ? std::stoi(csv.Value("num_warmup")) : 0;
  QCOMPARE(static_cast<int>(csv.rows.size()), std::stoi(csv.Value("num_samples")) + warmup);
  for (const std::vector<std::string>& row : csv.rows) {
    QCOMPARE(row.size(), csv.header.size());
    for (const std::string& field : row) QVERIFY2(IsNumber(field), field.c_str());
    QVERIFY(!std::isalpha(static_cast<unsigned char>(row.front().front())));
  }
  // The timing block.
  for (const char* tag : {"(Warm-up)", "(Sampling)", "(Total)"}) {
    const double seconds = ElapsedSeconds(csv, tag);
    QVERIFY2(std::isfinite(seconds) && seconds >= 0.0, tag);
  }
}

double inf() { return std::numeric_limits<double>::infinity(); }

std::string DocumentedFile() { return std::string(BPS_TEST_DATA_DIR) + "/cmdstan/bernoulli_output_1.csv"; }

// A chain with every kind of value: fractions needing 17 digits, large and tiny magnitudes,
// NaN and infinities in non-leading columns.
CmdStanChain SampleChain() {
  CmdStanChain chain;
  chain.id = 3;
  chain.sampler_columns = {"accept_stat__", "log_J_hat__"};
  chain.parameters = {"k1_phi_x", "k_s2"};
  chain.values = {-12.345678901234567, 1.0, -3.25, 0.1, -1e-300,
                  -inf(),              0.0, -inf(), 2.5e12, std::numeric_limits<double>::quiet_NaN(),
                  -7.0,                1.0, inf(),  -0.0, 1.0 / 3.0};
  return chain;
}

}  // namespace

class CmdStanCsvTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  // The checker itself against the documentation's file: it must pass there, or it checks
  // something CmdStan does not do.
  void DocumentedFileHasTheLayout() {
    const StanCsv csv = ReadStanCsv(DocumentedFile());
    CheckLayout(csv);
    QCOMPARE(csv.rows.size(), std::size_t{5});
    QCOMPARE(csv.header.size(), std::size_t{8});
    QCOMPARE(csv.inner_comments.size(), std::size_t{4});  // the adaptation block
    QCOMPARE(ElapsedSeconds(csv, "(Total)"), 0.007);
  }

  void OurFileHasTheDocumentedLayout() {
    const std::string path = Write(SampleChain(), "ours.csv");
    const StanCsv ours = ReadStanCsv(path);
    CheckLayout(ours);
    const StanCsv documented = ReadStanCsv(DocumentedFile());
    // The keys both files have, at the same depth and in the same order ("file" is the data
    // file there and the output file here, so it is left out).
    std::vector<std::pair<std::string, int>> shared_ours;
    std::vector<std::pair<std::string, int>> shared_documented;
    std::map<std::string, int> in_ours;
    for (const auto& [key, entry] : ours.config) in_ours[key] = entry.depth;
    for (const auto& [key, entry] : documented.config) {
      if (key == "file" || in_ours.count(key) == 0) continue;
      shared_documented.push_back({key, entry.depth});
    }
    std::map<std::string, int> in_documented;
    for (const auto& [key, entry] : documented.config) in_documented[key] = entry.depth;
    for (const auto& [key, entry] : ours.config) {
      if (key == "file" || in_documented.count(key) == 0) continue;
      shared_ours.push_back({key, entry.depth});
    }
    QCOMPARE(shared_ours, shared_documented);
    // Every key a reader needs is among them (CheckLayout asked for them in both).
    QVERIFY(shared_ours.size() >= 10);
    // The sections CmdStan's tree has, at the same depths.
    for (const std::pair<std::string, int>& section :
         std::vector<std::pair<std::string, int>>{{"sample", 1}, {"random", 0}, {"output", 0}}) {
      QVERIFY(std::find(ours.sections.begin(), ours.sections.end(), section) != ours.sections.end());
      QVERIFY(std::find(documented.sections.begin(), documented.sections.end(), section) !=
              documented.sections.end());
    }
    // No comment inside the draws (we have no adaptation block), and the closing block has the
    // documented shape: "#", three "Elapsed Time" lines, "#".
    QVERIFY(ours.inner_comments.empty());
    QCOMPARE(ours.final_comments.size(), documented.final_comments.size());
    QCOMPARE(ours.Value("id"), std::string("3"));
    QCOMPARE(ours.Value("num_warmup"), std::string("0"));
    QCOMPARE(ours.Value("file"), std::string("output_3.csv"));
    QCOMPARE(ours.Value("seed"), std::string("18446744073709551615"));  // uint64 max, exactly
    QCOMPARE(ElapsedSeconds(ours, "(Sampling)"), 1.25);
  }

  // Every value reads back as the same double (%.17g), non-finite ones as CmdStan writes them.
  void ValuesReadBackExactly() {
    const CmdStanChain chain = SampleChain();
    const StanCsv csv = ReadStanCsv(Write(chain, "values.csv"));
    const std::vector<std::string> header = {"lp__", "accept_stat__", "log_J_hat__", "k1_phi_x", "k_s2"};
    QCOMPARE(csv.header, header);
    QCOMPARE(static_cast<int>(csv.rows.size()), chain.draws());
    for (int i = 0; i < chain.draws(); ++i) {
      for (int k = 0; k < chain.columns(); ++k) {
        const double expected = chain.values[static_cast<std::size_t>(i * chain.columns() + k)];
        const std::string& field = csv.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
        const double read = std::strtod(field.c_str(), nullptr);
        if (std::isnan(expected)) {
          QCOMPARE(field, std::string("nan"));
        } else {
          QCOMPARE(read, expected);
          QCOMPARE(std::signbit(read), std::signbit(expected));
        }
      }
    }
    QCOMPARE(csv.rows[1][0], std::string("-inf"));
    QCOMPARE(csv.rows[2][2], std::string("inf"));
  }

  void NamesAreValidIdentifiers() {
    QCOMPARE(CmdStanName("k1_phi_x"), std::string("k1_phi_x"));
    QCOMPARE(CmdStanName("cartpole-quadratic.n1"), std::string("cartpole_quadratic_n1"));
    QCOMPARE(CmdStanName("theta.1"), std::string("theta_1"));  // '.' would be an index
    QCOMPARE(CmdStanName("1st"), std::string("p1st"));
    QCOMPARE(CmdStanName("_x"), std::string("p_x"));
    QCOMPARE(CmdStanName(""), std::string("p"));
    QCOMPARE(CmdStanName("gain__"), std::string("gain_"));  // "__" marks a sampler column
    // The space and φ's two UTF-8 bytes become "___", cut to one '_' at the end.
    QCOMPARE(CmdStanName("k φ"), std::string("k_"));
    QCOMPARE(CmdStanName("k φ x"), std::string("k____x"));
    for (const std::string& name : {std::string("a-b"), std::string("9"), std::string("x__"),
                                    std::string("k φ")}) {
      QVERIFY2(IsParameterColumn(CmdStanName(name)), name.c_str());
      QCOMPARE(CmdStanName(CmdStanName(name)), CmdStanName(name));  // idempotent
    }
    const std::vector<std::string> unique = CmdStanNames({"k.1", "k_1", "k-1", "other"});
    QCOMPARE(unique, (std::vector<std::string>{"k_1", "k_1_2", "k_1_3", "other"}));
    QCOMPARE(CmdStanFileName(2), std::string("output_2.csv"));
  }

  void InconsistentChainsAreRefused() {
    CmdStanChain ragged = SampleChain();
    ragged.values.pop_back();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Write(ragged, "ragged.csv"));
    CmdStanChain sampler = SampleChain();
    sampler.sampler_columns[1] = "log_J_hat";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Write(sampler, "sampler.csv"));
    CmdStanChain parameter = SampleChain();
    parameter.parameters[0] = "k.1";
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Write(parameter, "parameter.csv"));
  }

 private:
  std::string Write(const CmdStanChain& chain, const std::string& name) {
    const std::string path = dir_.filePath(QString::fromStdString(name)).toStdString();
    std::FILE* file = std::fopen(path.c_str(), "w");
    if (file == nullptr) throw std::runtime_error("cannot write " + path);
    CmdStanConfig config;
    config.model = "test_model";
    config.seed = std::numeric_limits<std::uint64_t>::max();
    config.algorithm = "pmmh";
    config.settings = {{"particles", "10"}, {"metric", "dense_e"}};
    config.seconds = 1.25;
    try {
      WriteCmdStanCsv(file, config, chain);
    } catch (...) {
      std::fclose(file);
      throw;
    }
    std::fclose(file);
    return path;
  }

  QTemporaryDir dir_;
};

}  // namespace bps

QTEST_APPLESS_MAIN(bps::CmdStanCsvTest)
#include "cmdstan_csv_test.moc"
