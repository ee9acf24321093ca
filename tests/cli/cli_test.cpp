// End-to-end tests of `shclip`: each test runs the built binary (SHCLIP_CLI_PATH) with stdin read
// from a temporary file (or a pipe, for the streaming test) and checks its stdout, stderr and exit
// code. Output lines are parsed with nlohmann::json, independently of the CLI's own reader.
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#ifndef SHCLIP_CLI_PATH
#error "SHCLIP_CLI_PATH must name the shclip binary"
#endif

extern char** environ;

namespace {

using nlohmann::json;
using Vertex = std::array<double, 3>;
using Polygon = std::vector<Vertex>;

constexpr double kPi = std::numbers::pi;
const double kY00 = 1 / std::sqrt(4 * kPi);  // y(0,0)

// The octant x, y, z >= 0, counter-clockwise as seen from the centre: solid angle pi/2.
const Polygon kOctant = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}};

// --- running the binary --------------------------------------------------------------------------

class TempFile {
 public:
  TempFile() {
    const char* directory = std::getenv("TMPDIR");
    path_ = std::string(directory && *directory ? directory : "/tmp") + "/shclip_cli_test_XXXXXX";
    const int fd = ::mkstemp(path_.data());
    if (fd < 0) throw std::runtime_error("mkstemp failed");
    ::close(fd);
  }
  ~TempFile() { ::unlink(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

  void write(const std::string& text) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << text;
  }
  std::string read() const {
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::string path_;
};

struct RunResult {
  int exit_code = -1;
  std::string out, err;
  std::vector<std::string> lines;  // stdout split at '\n'
};

std::vector<char*> make_argv(std::vector<std::string>& arguments) {
  arguments.insert(arguments.begin(), SHCLIP_CLI_PATH);
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  return argv;
}

int wait_for_exit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

RunResult run_cli(std::vector<std::string> arguments, const std::string& input) {
  TempFile in, out, err;
  in.write(input);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in.path().c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.path().c_str(), O_WRONLY | O_TRUNC, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err.path().c_str(), O_WRONLY | O_TRUNC, 0);
  std::vector<char*> argv = make_argv(arguments);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, SHCLIP_CLI_PATH, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  RunResult result;
  if (spawned != 0) {
    ADD_FAILURE() << "could not start " << SHCLIP_CLI_PATH << ": " << std::strerror(spawned);
    return result;
  }
  result.exit_code = wait_for_exit(pid);
  result.out = out.read();
  result.err = err.read();
  std::istringstream lines(result.out);
  for (std::string line; std::getline(lines, line);) result.lines.push_back(line);
  return result;
}

RunResult integrate(const std::string& input, std::vector<std::string> flags = {}) {
  flags.insert(flags.begin(), "integrate");
  return run_cli(std::move(flags), input);
}

// Every output line parsed; a line that is not a JSON object fails the test.
std::vector<json> answers(const RunResult& run) {
  std::vector<json> parsed;
  for (const std::string& line : run.lines) {
    json value = json::parse(line, nullptr, /*allow_exceptions=*/false);
    EXPECT_TRUE(value.is_object()) << "output line is not a JSON object: " << line;
    parsed.push_back(std::move(value));
  }
  return parsed;
}

// --- building queries ----------------------------------------------------------------------------

json query(const Polygon& polygon, int order) {
  json q;
  q["polygon"] = polygon;
  if (order > 0) q["order"] = order;
  return q;
}

std::string lines_of(const std::vector<json>& queries) {
  std::string text;
  for (const json& q : queries) text += q.dump() + "\n";
  return text;
}

Polygon reversed(Polygon polygon) {
  std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

std::vector<double> basis_of(const json& answer) {
  EXPECT_TRUE(answer.contains("basis")) << answer.dump();
  if (!answer.contains("basis")) return {};
  return answer["basis"].get<std::vector<double>>();
}

// The signed solid angle (positive counter-clockwise seen from the centre) by a fan of
// Van Oosterom-Strackee triangles: an independent check of basis[0] = solid angle * y(0,0).
double solid_angle(const Polygon& polygon) {
  auto unit = [](const Vertex& v) {
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return Vertex{v[0] / length, v[1] / length, v[2] / length};
  };
  auto dot = [](const Vertex& a, const Vertex& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto det = [](const Vertex& a, const Vertex& b, const Vertex& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
  };
  double total = 0;
  const Vertex a = unit(polygon[0]);
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const Vertex b = unit(polygon[i]), c = unit(polygon[i + 1]);
    total += -2 * std::atan2(det(a, b, c), 1 + dot(a, b) + dot(b, c) + dot(c, a));
  }
  return total;
}

// A deterministic generator for test polygons and coefficients.
class Random {
 public:
  explicit Random(unsigned long long seed) : state_(seed) {}
  double uniform(double low, double high) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return low + (high - low) * static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }
  // A convex polygon of `count` vertices on a cone of half-angle ~radius around a random axis.
  Polygon polygon(int count, double radius) {
    const double z = uniform(-1, 1), phi = uniform(0, 2 * kPi), s = std::sqrt(1 - z * z);
    const Vertex centre{s * std::cos(phi), s * std::sin(phi), z};
    const Vertex helper = std::fabs(centre[0]) < 0.9 ? Vertex{1, 0, 0} : Vertex{0, 1, 0};
    Vertex u{centre[1] * helper[2] - centre[2] * helper[1], centre[2] * helper[0] - centre[0] * helper[2],
             centre[0] * helper[1] - centre[1] * helper[0]};
    const double length = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& component : u) component /= length;
    const Vertex v{centre[1] * u[2] - centre[2] * u[1], centre[2] * u[0] - centre[0] * u[2],
                   centre[0] * u[1] - centre[1] * u[0]};
    Polygon polygon;
    const double start = uniform(0, 2 * kPi);
    for (int i = 0; i < count; ++i) {
      const double angle = start + 2 * kPi * (i + uniform(0.1, 0.9)) / count;
      Vertex p;
      for (int k = 0; k < 3; ++k)
        p[k] = centre[k] + radius * (std::cos(angle) * u[k] + std::sin(angle) * v[k]);
      polygon.push_back(p);
    }
    return polygon;
  }

 private:
  unsigned long long state_;
};

std::string format_g(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  return buffer;
}

// The number tokens of the "basis" array of one raw output line.
std::vector<std::string> basis_tokens(const std::string& line) {
  const std::size_t open = line.find("\"basis\":[");
  if (open == std::string::npos) return {};
  const std::size_t start = open + 9, close = line.find(']', start);
  std::vector<std::string> tokens;
  std::istringstream list(line.substr(start, close - start));
  for (std::string token; std::getline(list, token, ',');) tokens.push_back(token);
  return tokens;
}

// --- the tests -----------------------------------------------------------------------------------

TEST(CliIntegrate, OctantBasisAndIntegral) {
  json q = query(kOctant, 2);
  q["coeffs"] = {1, 0, 0, 0};
  const RunResult run = integrate(lines_of({q, query(kOctant, 2)}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), 2u);
  const std::vector<double> basis = basis_of(out[0]);
  ASSERT_EQ(basis.size(), 4u);
  const double expected = (kPi / 2) * kY00;
  EXPECT_NEAR(basis[0], expected, 1e-14);
  ASSERT_TRUE(out[0].contains("integral"));
  EXPECT_NEAR(out[0]["integral"].get<double>(), expected, 1e-14);
  // Band 1 by the Condon-Shortley convention: y(1,-1) ~ -y, y(1,0) ~ z, y(1,1) ~ -x, and each of
  // x, y, z integrates to pi/4 over the octant.
  const double band1 = std::sqrt(3 / (4 * kPi)) * kPi / 4;
  EXPECT_NEAR(basis[1], -band1, 1e-14);
  EXPECT_NEAR(basis[2], band1, 1e-14);
  EXPECT_NEAR(basis[3], -band1, 1e-14);
  // Without coeffs (or a lobe) there is no "integral", and no "id" unless one is given.
  EXPECT_FALSE(out[1].contains("integral"));
  EXPECT_FALSE(out[1].contains("id"));
  EXPECT_EQ(basis_of(out[1]), basis);
}

TEST(CliIntegrate, ReversedPolygonNegates) {
  json forward = query(kOctant, 3), backward = query(reversed(kOctant), 3);
  std::vector<double> coeffs(9);
  for (int i = 0; i < 9; ++i) coeffs[i] = 0.1 * (i + 1) * (i % 2 ? -1 : 1);
  forward["coeffs"] = backward["coeffs"] = coeffs;
  const RunResult run = integrate(lines_of({forward, backward}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), 2u);
  const std::vector<double> a = basis_of(out[0]), b = basis_of(out[1]);
  ASSERT_EQ(a.size(), 9u);
  ASSERT_EQ(b.size(), 9u);
  EXPECT_GT(a[0], 0);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(b[i], -a[i], 1e-14) << "basis " << i;
  EXPECT_NEAR(out[1]["integral"].get<double>(), -out[0]["integral"].get<double>(), 1e-14);
  EXPECT_NE(out[0]["integral"].get<double>(), 0);
}

TEST(CliIntegrate, IdIsEchoedAsTheSameJsonValue) {
  const std::vector<json> ids = {7, -3, 2.5, "seven", json::parse(R"({"a": [1, "x", null], "b": {"c": true}})"),
                                 json::array({1, 2}), nullptr, "quote \" and \u00e9"};
  std::vector<json> queries;
  for (const json& id : ids) {
    json q = query(kOctant, 1);
    q["id"] = id;
    queries.push_back(q);
  }
  // The id also comes back on an error line, wherever it stands in the object.
  queries.push_back(json::parse(R"({"id": {"bad": 1}, "polygon": [[1,0,0],[0,0,1]], "order": 1})"));
  const RunResult run = integrate(lines_of(queries));
  EXPECT_EQ(run.exit_code, 1);
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), ids.size() + 1);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    ASSERT_TRUE(out[i].contains("id")) << out[i].dump();
    EXPECT_EQ(out[i]["id"], ids[i]);
    EXPECT_TRUE(out[i].contains("basis"));
  }
  EXPECT_EQ(out.back()["id"], json::parse(R"({"bad": 1})"));
  EXPECT_TRUE(out.back().contains("error"));
  // Numbers are echoed as written (same value, same text).
  const RunResult raw = integrate(R"({"id": 1.50E+3, "polygon": [[1,0,0],[0,0,1],[0,1,0]], "order": 1})" "\n");
  ASSERT_EQ(raw.lines.size(), 1u);
  EXPECT_EQ(raw.lines[0].rfind("{\"id\":1.50E+3,", 0), 0u) << raw.lines[0];
}

TEST(CliIntegrate, OrderFlagAndPerLineOrder) {
  const std::string input = lines_of({query(kOctant, 0), query(kOctant, 2), query(kOctant, 5)});
  const RunResult with_flag = integrate(input, {"--order", "3"});
  ASSERT_EQ(with_flag.exit_code, 0) << with_flag.err;
  std::vector<json> out = answers(with_flag);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(basis_of(out[0]).size(), 9u);   // the flag
  EXPECT_EQ(basis_of(out[1]).size(), 4u);   // the line's order wins
  EXPECT_EQ(basis_of(out[2]).size(), 25u);
  const RunResult equals_form = integrate(input, {"--order=4"});
  ASSERT_EQ(equals_form.exit_code, 0);
  EXPECT_EQ(basis_of(answers(equals_form)[0]).size(), 16u);
  // Without the flag, the line without "order" fails and the others are answered.
  const RunResult without_flag = integrate(input);
  EXPECT_EQ(without_flag.exit_code, 1);
  out = answers(without_flag);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].contains("error"));
  EXPECT_FALSE(out[0].contains("basis"));
  EXPECT_EQ(basis_of(out[1]).size(), 4u);
  EXPECT_EQ(basis_of(out[2]).size(), 25u);
}

TEST(CliIntegrate, EveryErrorKindGivesAnErrorLineAndTheOthersGoOn) {
  struct Case {
    const char* what;
    std::string line;  // with "id": "bad" where the id can be read
    bool id_readable;
  };
  const std::string octant = R"("polygon": [[1,0,0],[0,0,1],[0,1,0]])";
  std::string many_vertices = R"({"polygon": [)";
  for (int i = 0; i < 33; ++i) {
    const double angle = 2 * kPi * i / 33;
    if (i > 0) many_vertices += ',';
    many_vertices += json::array({std::cos(angle), std::sin(angle), 1.0}).dump();
  }
  many_vertices += R"(], "order": 2, "id": "bad"})";
  const std::vector<Case> cases = {
      {"malformed JSON", R"({"polygon": [[1,0,0],[0,0,1],[0,1,0]], "order": 2, "id": "bad")", false},
      {"not JSON at all", "polygon please", false},
      {"trailing garbage", "{" + octant + R"(, "order": 2, "id": "bad"} x)", false},
      {"NaN literal", R"({"polygon": [[1,0,0],[0,0,1],[0,1,NaN]], "order": 2, "id": "bad"})", false},
      {"overflow to Inf in a vertex", R"({"polygon": [[1,0,0],[0,0,1],[0,1,1e999]], "order": 2, "id": "bad"})", true},
      {"overflow to -Inf in coeffs", "{" + octant + R"(, "order": 1, "coeffs": [-1e400], "id": "bad"})", true},
      {"overflow in an unknown key", "{" + octant + R"(, "order": 1, "extra": [1e999], "id": "bad"})", true},
      {"2 vertices", R"({"polygon": [[1,0,0],[0,0,1]], "order": 2, "id": "bad"})", true},
      {"33 vertices", many_vertices, true},
      {"a vertex with 2 components", R"({"polygon": [[1,0,0],[0,1],[0,1,0]], "order": 2, "id": "bad"})", true},
      {"a non-numeric vertex", R"({"polygon": [[1,0,0],[0,"z",1],[0,1,0]], "order": 2, "id": "bad"})", true},
      {"no polygon", R"({"order": 2, "id": "bad"})", true},
      {"a zero vertex", R"({"polygon": [[1,0,0],[0,0,0],[0,1,0]], "order": 2, "id": "bad"})", true},
      {"antipodal consecutive vertices", R"({"polygon": [[1,0,0],[-2,0,0],[0,1,0]], "order": 2, "id": "bad"})", true},
      {"antipodal last and first", R"({"polygon": [[1,0,0],[0,1,0],[-1,0,0]], "order": 2, "id": "bad"})", true},
      {"a zero normal", "{" + octant + R"(, "order": 2, "normal": [0,0,0], "id": "bad"})", true},
      {"no order", "{" + octant + R"(, "id": "bad"})", true},
      {"order 0", "{" + octant + R"(, "order": 0, "id": "bad"})", true},
      {"order 41", "{" + octant + R"(, "order": 41, "id": "bad"})", true},
      {"order 2.5", "{" + octant + R"(, "order": 2.5, "id": "bad"})", true},
      {"order as a string", "{" + octant + R"(, "order": "2", "id": "bad"})", true},
      {"too few coefficients", "{" + octant + R"(, "order": 2, "coeffs": [1,0,0], "id": "bad"})", true},
      {"too many coefficients", "{" + octant + R"(, "order": 1, "coeffs": [1,0], "id": "bad"})", true},
      {"an unknown lobe kind", "{" + octant + R"(, "order": 2, "lobe": {"kind": "ggx", "axis": [0,0,1]}, "id": "bad"})", true},
      {"hg with |g| >= 1", "{" + octant + R"(, "order": 4, "lobe": {"kind": "hg", "axis": [0,0,1], "g": 1.5}, "id": "bad"})", true},
      {"schlick with |k| >= 1", "{" + octant + R"(, "order": 4, "lobe": {"kind": "schlick", "axis": [0,0,1], "g": -1}, "id": "bad"})", true},
      {"phong with a negative exponent", "{" + octant + R"(, "order": 4, "lobe": {"kind": "phong", "axis": [0,0,1], "exponent": -2}, "id": "bad"})", true},
      {"a lobe without an axis", "{" + octant + R"(, "order": 4, "lobe": {"kind": "cosine"}, "id": "bad"})", true},
      {"a zero lobe axis", "{" + octant + R"(, "order": 4, "lobe": {"kind": "cosine", "axis": [0,0,0]}, "id": "bad"})", true},
      {"a line that is not an object", R"([1, 2, 3])", false},
  };
  const std::string good_before = "{" + octant + R"(, "order": 2, "id": "before"})";
  const std::string good_after = "{" + octant + R"(, "order": 2, "id": "after"})";
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const RunResult run = integrate(good_before + "\n" + c.line + "\n" + good_after + "\n");
    EXPECT_EQ(run.exit_code, 1);
    const std::vector<json> out = answers(run);
    ASSERT_EQ(out.size(), 3u) << run.out;
    EXPECT_EQ(out[0].value("id", json()), "before");
    EXPECT_EQ(basis_of(out[0]).size(), 4u);
    ASSERT_TRUE(out[1].contains("error")) << out[1].dump();
    EXPECT_TRUE(out[1]["error"].is_string());
    EXPECT_FALSE(out[1]["error"].get<std::string>().empty());
    EXPECT_FALSE(out[1].contains("basis"));
    if (c.id_readable) {
      EXPECT_EQ(out[1].value("id", json()), "bad") << out[1].dump();
    }
    EXPECT_EQ(out[2].value("id", json()), "after");
    EXPECT_EQ(basis_of(out[2]).size(), 4u);
  }
}

TEST(CliIntegrate, ErrorMessagesNameTheProblem) {
  const std::string octant = R"("polygon": [[1,0,0],[0,0,1],[0,1,0]])";
  const std::string input = "{" + octant + R"(, "order": 2, "coeffs": [1,0,0]})" "\n"
                            "{" + octant + R"(, "order": 2, "lobe": {"kind": "ggx", "axis": [0,0,1]}})" "\n"
                            R"({"polygon": [[1,0,0],[0,0,1]], "order": 2})" "\n";
  const RunResult run = integrate(input);
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NE(out[0]["error"].get<std::string>().find("4 coefficients"), std::string::npos) << out[0];
  EXPECT_NE(out[1]["error"].get<std::string>().find("ggx"), std::string::npos) << out[1];
  EXPECT_NE(out[2]["error"].get<std::string>().find("3 vertices"), std::string::npos) << out[2];
}

TEST(CliIntegrate, FloatPrecisionAgreesWithDouble) {
  Random random(7);
  std::vector<json> queries;
  for (int i = 0; i < 20; ++i) {
    json q = query(random.polygon(3 + i % 5, random.uniform(0.2, 1.2)), 8);
    std::vector<double> coeffs(64);
    for (double& c : coeffs) c = random.uniform(-1, 1);
    q["coeffs"] = coeffs;
    queries.push_back(q);
  }
  const std::string input = lines_of(queries);
  const RunResult in_double = integrate(input, {"--precision", "double"});
  const RunResult in_float = integrate(input, {"--precision", "float"});
  ASSERT_EQ(in_double.exit_code, 0) << in_double.err;
  ASSERT_EQ(in_float.exit_code, 0) << in_float.err;
  const std::vector<json> d = answers(in_double), f = answers(in_float);
  ASSERT_EQ(d.size(), queries.size());
  ASSERT_EQ(f.size(), queries.size());
  double largest_difference = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const std::vector<double> bd = basis_of(d[i]), bf = basis_of(f[i]);
    ASSERT_EQ(bd.size(), 64u);
    ASSERT_EQ(bf.size(), 64u);
    for (int k = 0; k < 64; ++k) {
      EXPECT_NEAR(bf[k], bd[k], 2e-6) << "query " << i << " basis " << k;
      largest_difference = std::max(largest_difference, std::fabs(bf[k] - bd[k]));
    }
    EXPECT_NEAR(f[i]["integral"].get<double>(), d[i]["integral"].get<double>(), 1e-5);
  }
  // The float run really is float: it differs from double by more than double rounding.
  EXPECT_GT(largest_difference, 1e-12);
  // Float values are printed with %.9g; each reads back to a float.
  for (const std::string& token : basis_tokens(in_float.lines[0])) {
    const double value = std::strtod(token.c_str(), nullptr);
    EXPECT_EQ(token, format_g(value, 9));
    EXPECT_EQ(format_g(static_cast<float>(value), 9), token);  // reads back, as a float, to itself
  }
}

TEST(CliIntegrate, DoubleNumbersArePrintedWithSeventeenDigits) {
  Random random(11);
  const RunResult run = integrate(lines_of({query(random.polygon(5, 0.7), 6)}));
  ASSERT_EQ(run.exit_code, 0);
  ASSERT_EQ(run.lines.size(), 1u);
  const std::vector<std::string> tokens = basis_tokens(run.lines[0]);
  ASSERT_EQ(tokens.size(), 36u);
  int long_tokens = 0;
  for (const std::string& token : tokens) {
    const double value = std::strtod(token.c_str(), nullptr);
    EXPECT_EQ(token, format_g(value, 17));
    if (token.find_first_of("123456789") != std::string::npos && token.size() >= 17) ++long_tokens;
  }
  EXPECT_GT(long_tokens, 0);
}

TEST(CliIntegrate, NormalClipsThePolygon) {
  // A polygon entirely below the horizon of +z: the clipped region is empty, everything is zero.
  const Polygon below = {{1, 0, -1}, {0, 0, -1}, {0, 1, -1}};
  json empty = query(below, 3);
  empty["normal"] = {0, 0, 1};
  empty["coeffs"] = std::vector<double>(9, 1.0);
  json unclipped = query(below, 3);  // the same without the normal is not zero
  // Half of the octant (x >= y) lies on the positive side of the normal (1, -1, 0).
  json half = query(kOctant, 2);
  half["normal"] = {1, -1, 0};
  // A normal that keeps the whole octant changes nothing.
  json whole = query(kOctant, 2);
  whole["normal"] = {1, 1, 1};
  // Any positive scale of the normal is the same normal.
  json scaled = query(kOctant, 2);
  scaled["normal"] = {3, -3, 0};
  const RunResult run = integrate(lines_of({empty, unclipped, half, whole, scaled}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), 5u);
  const std::vector<double> zeros = basis_of(out[0]);
  ASSERT_EQ(zeros.size(), 9u);
  for (double value : zeros) EXPECT_EQ(value, 0);
  EXPECT_EQ(out[0]["integral"].get<double>(), 0);
  EXPECT_NE(basis_of(out[1])[0], 0);
  EXPECT_NEAR(basis_of(out[2])[0], (kPi / 4) * kY00, 1e-14);
  // Over the half x >= y, x integrates to more than y (over the whole octant they are equal):
  // basis[3] ~ -x, basis[1] ~ -y.
  EXPECT_LT(basis_of(out[2])[3], basis_of(out[2])[1] - 0.01);
  const std::vector<double> octant = basis_of(answers(integrate(lines_of({query(kOctant, 2)})))[0]);
  const std::vector<double> kept = basis_of(out[3]);
  ASSERT_EQ(kept.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(kept[i], octant[i], 1e-14);
  const std::vector<double> half_basis = basis_of(out[2]), scaled_basis = basis_of(out[4]);
  ASSERT_EQ(scaled_basis.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(scaled_basis[i], half_basis[i], 1e-14);
}

TEST(CliIntegrate, LobeQueries) {
  auto lobe_query = [](json lobe, int order) {
    json q = query(kOctant, order);
    q["lobe"] = std::move(lobe);
    return q;
  };
  const std::vector<json> queries = {
      // integral of max(0, z) over the octant = pi/4
      lobe_query({{"kind", "cosine"}, {"axis", {0, 0, 1}}}, 2),
      lobe_query({{"kind", "cosine"}, {"axis", {0, 0, 5}}}, 6),  // any positive axis length
      // HG with g = 0 is isotropic 1/(4 pi): (pi/2)/(4 pi) = 1/8
      lobe_query({{"kind", "hg"}, {"axis", {0, 0, 1}}, {"g", 0}}, 4),
      lobe_query({{"kind", "hg"}, {"axis", {0.3, -0.2, 1}}}, 4),  // g defaults to 0
      lobe_query({{"kind", "schlick"}, {"axis", {1, 1, 0}}, {"g", 0}}, 3),
      // phong n = 3: (n+1)/(2 pi) * integral of z^3 over the octant (pi/8) = 1/4; needs order 4
      lobe_query({{"kind", "phong"}, {"axis", {0, 0, 1}}, {"exponent", 3}}, 3),
      lobe_query({{"kind", "phong"}, {"axis", {0, 0, 1}}, {"exponent", 3}}, 4),
      // phong with the default exponent 1: 2/(2 pi) * pi/4 = 1/4
      lobe_query({{"kind", "phong"}, {"axis", {0, 0, 1}}}, 2),
      // a forward HG lobe pointing into the octant integrates to more than the isotropic 1/8
      lobe_query({{"kind", "hg"}, {"axis", {1, 1, 1}}, {"g", 0.5}}, 20),
  };
  const RunResult run = integrate(lines_of(queries));
  EXPECT_EQ(run.exit_code, 1);  // the order-3 phong query fails
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), queries.size());
  auto integral = [&out](std::size_t i) {
    EXPECT_TRUE(out[i].contains("integral")) << out[i].dump();
    return out[i].value("integral", std::nan(""));
  };
  EXPECT_NEAR(integral(0), kPi / 4, 1e-13);
  EXPECT_NEAR(integral(1), kPi / 4, 1e-13);
  EXPECT_NEAR(integral(2), 1.0 / 8, 1e-13);
  EXPECT_NEAR(integral(3), 1.0 / 8, 1e-13);
  EXPECT_NEAR(integral(4), 1.0 / 8, 1e-13);
  EXPECT_TRUE(out[5].contains("error")) << out[5].dump();
  EXPECT_FALSE(out[5].contains("basis"));
  EXPECT_NEAR(integral(6), 0.25, 1e-13);
  EXPECT_NEAR(integral(7), 0.25, 1e-13);
  EXPECT_GT(integral(8), 0.2);
  EXPECT_LT(integral(8), 1.0);
  // A lobe query still answers the polygon's basis integrals.
  EXPECT_EQ(basis_of(out[0]).size(), 4u);
  EXPECT_NEAR(basis_of(out[0])[0], (kPi / 2) * kY00, 1e-14);
  // A lobe over a clipped-away region integrates to zero.
  json clipped = lobe_query({{"kind", "cosine"}, {"axis", {0, 0, 1}}}, 2);
  clipped["normal"] = {-1, -1, -1};
  const std::vector<json> zero = answers(integrate(lines_of({clipped})));
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].value("integral", 1.0), 0);
}

TEST(CliIntegrate, UnknownKeysAreIgnored) {
  json plain = query(kOctant, 3);
  plain["coeffs"] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  json extra = plain;
  extra["comment"] = "not a field";
  extra["weights"] = {1e300, -2, {{"polygon", "nested, ignored"}}};
  extra["nested"] = {{"order", 40}, {"coeffs", "x"}, {"id", 99}};
  extra["flag"] = true;
  extra["nothing"] = nullptr;
  const RunResult run = integrate(lines_of({plain, extra}));
  ASSERT_EQ(run.exit_code, 0) << run.out;
  ASSERT_EQ(run.lines.size(), 2u);
  EXPECT_EQ(run.lines[0], run.lines[1]);
  EXPECT_FALSE(answers(run)[1].contains("id"));
}

TEST(CliIntegrate, BlankLinesAreSkipped) {
  const std::string line = query(kOctant, 1).dump();
  const std::string input = "\n" + line + "\n\n   \n\t\n" + line + "\r\n\r\n" + line;  // no final newline
  const RunResult run = integrate(input);
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), 3u);
  for (const json& answer : out) EXPECT_NEAR(basis_of(answer)[0], (kPi / 2) * kY00, 1e-14);
  const RunResult empty = integrate("");
  EXPECT_EQ(empty.exit_code, 0);
  EXPECT_TRUE(empty.out.empty());
}

TEST(CliIntegrate, OverlongLineIsAnErrorAndTheRestGoOn) {
  const std::string good = query(kOctant, 1).dump();
  json huge = query(kOctant, 1);
  huge["padding"] = std::string(std::size_t(17) << 20, 'x');  // over the 16 MiB line limit
  const std::string big = huge.dump();
  const RunResult run = integrate(good + "\n" + big + "\n" + good + "\n" + big);
  EXPECT_EQ(run.exit_code, 1);
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_TRUE(out[0].contains("basis"));
  EXPECT_TRUE(out[1].contains("error"));
  EXPECT_TRUE(out[2].contains("basis"));
  EXPECT_TRUE(out[3].contains("error"));  // also without a final newline
}

TEST(CliIntegrate, MethodsAgree) {
  Random random(3);
  const std::string input = lines_of({query(random.polygon(4, 0.8), 6), query(kOctant, 6)});
  const RunResult legendre = integrate(input, {"--method", "legendre"});
  const RunResult zhf = integrate(input, {"--method", "zhf"});
  ASSERT_EQ(legendre.exit_code, 0);
  ASSERT_EQ(zhf.exit_code, 0);
  const std::vector<json> a = answers(legendre), b = answers(zhf);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (int q = 0; q < 2; ++q) {
    const std::vector<double> x = basis_of(a[q]), y = basis_of(b[q]);
    ASSERT_EQ(x.size(), 36u);
    ASSERT_EQ(y.size(), 36u);
    for (int i = 0; i < 36; ++i) EXPECT_NEAR(x[i], y[i], 1e-8) << "query " << q << " basis " << i;
  }
  // ... but they are different computations: the flag is not ignored.
  EXPECT_NE(legendre.out, zhf.out);
}

TEST(CliCommandLine, HelpExitsZero) {
  const RunResult main_help = run_cli({"--help"}, "");
  EXPECT_EQ(main_help.exit_code, 0);
  EXPECT_NE(main_help.out.find("integrate"), std::string::npos);
  EXPECT_NE(main_help.out.find("Condon-Shortley"), std::string::npos);
  const RunResult integrate_help = run_cli({"integrate", "--help"}, "");
  EXPECT_EQ(integrate_help.exit_code, 0);
  for (const char* word : {"--order", "--precision", "--method", "--backend", "coeffs", "normal", "lobe",
                           "schlick", "%.17g", "l(l+1)+m", "counter-clockwise", "Exit status"})
    EXPECT_NE(integrate_help.out.find(word), std::string::npos) << word;
  EXPECT_EQ(run_cli({"-h"}, "").exit_code, 0);
  EXPECT_EQ(run_cli({"integrate", "-h"}, "").exit_code, 0);
}

TEST(CliCommandLine, BadUsageExitsTwo) {
  const std::string line = query(kOctant, 1).dump() + "\n";
  const std::vector<std::vector<std::string>> bad = {
      {"integrate", "--bogus"},
      {"integrate", "--precision", "half"},
      {"integrate", "--precision"},
      {"integrate", "--method", "monte-carlo"},
      {"integrate", "--order", "0"},
      {"integrate", "--order", "41"},
      {"integrate", "--order", "3x"},
      {"integrate", "--backend", "metal"},
      {"integrate", "stray"},
  };
  for (const std::vector<std::string>& arguments : bad) {
    const RunResult run = run_cli(arguments, line);
    EXPECT_EQ(run.exit_code, 2) << arguments.back();
    EXPECT_FALSE(run.err.empty()) << arguments.back();
    EXPECT_TRUE(run.out.empty()) << arguments.back();
  }
  const RunResult no_command = run_cli({}, "");
  EXPECT_EQ(no_command.exit_code, 2);
  EXPECT_NE(no_command.err.find("Usage"), std::string::npos);
  const RunResult unknown = run_cli({"differentiate"}, line);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("Usage"), std::string::npos);
  EXPECT_TRUE(unknown.out.empty());
}

TEST(CliCommandLine, BackendOption) {
  const std::string line = query(kOctant, 1).dump() + "\n";
  const RunResult cpu = run_cli({"integrate", "--backend", "cpu"}, line);
  EXPECT_EQ(cpu.exit_code, 0);
  EXPECT_EQ(cpu.lines.size(), 1u);
  for (const char* gpu : {"gl", "vulkan"}) {
#if defined(SHCLIP_CLI_HAS_GPU_BACKENDS)
    // Built in: an explicit double is refused; without --precision the backend runs in float (or,
    // with no driver, says it cannot start: exit 2 either way, never a silent double run).
    const RunResult in_double = run_cli({"integrate", "--backend", gpu, "--precision", "double"}, line);
    EXPECT_EQ(in_double.exit_code, 2);
    EXPECT_NE(in_double.err.find("computes in float only"), std::string::npos) << in_double.err;
    EXPECT_TRUE(in_double.out.empty());
    const RunResult by_default = run_cli({"integrate", "--backend", gpu}, line);
    EXPECT_EQ(by_default.err.find("computes in float only"), std::string::npos) << by_default.err;
    if (by_default.exit_code == 0) EXPECT_EQ(by_default.lines.size(), 1u);
    else EXPECT_EQ(by_default.exit_code, 2);
#else
    const RunResult run = run_cli({"integrate", "--backend", gpu}, line);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find(std::string("backend '") + gpu + "' is not built into this shclip"), std::string::npos)
        << run.err;
    EXPECT_TRUE(run.out.empty());
#endif
  }
}

TEST(CliIntegrate, TwoThousandOrderTwentyQueries) {
  constexpr int kQueries = 2000, kOrder = 20, kCount = kOrder * kOrder;
  Random random(2024);
  std::vector<Polygon> polygons;
  std::vector<std::vector<double>> coefficients;
  std::string input;
  for (int i = 0; i < kQueries; ++i) {
    polygons.push_back(random.polygon(3 + i % 6, random.uniform(0.05, 1.0)));
    std::vector<double> c(kCount);
    for (double& value : c) value = random.uniform(-1, 1);
    json q = query(polygons.back(), kOrder);
    q["coeffs"] = c;
    q["id"] = i;
    coefficients.push_back(std::move(c));
    input += q.dump() + "\n";
  }
  const RunResult run = integrate(input);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> out = answers(run);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(kQueries));
  for (int i = 0; i < kQueries; ++i) {
    ASSERT_EQ(out[i].value("id", -1), i);
    const std::vector<double> basis = basis_of(out[i]);
    ASSERT_EQ(basis.size(), static_cast<std::size_t>(kCount));
    // basis[0] is the solid angle times y(0,0).
    EXPECT_NEAR(basis[0] / kY00, solid_angle(polygons[i]), 1e-10) << "query " << i;
    // The integral is the coefficients' dot product with the basis integrals.
    double dot = 0, scale = 0;
    for (int k = 0; k < kCount; ++k) {
      dot += coefficients[i][k] * basis[k];
      scale += std::fabs(coefficients[i][k] * basis[k]);
    }
    EXPECT_NEAR(out[i]["integral"].get<double>(), dot, 1e-12 * (1 + scale)) << "query " << i;
  }
}

// The answer to each line is written before shclip waits for the next one, so a program can
// drive it through pipes one query at a time (it does not buffer the whole input).
TEST(CliIntegrate, AnswersStreamThroughPipes) {
  int to_child[2], from_child[2];
  ASSERT_EQ(::pipe(to_child), 0);
  ASSERT_EQ(::pipe(from_child), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_child[0], 0);
  posix_spawn_file_actions_adddup2(&actions, from_child[1], 1);
  posix_spawn_file_actions_addclose(&actions, to_child[1]);
  posix_spawn_file_actions_addclose(&actions, from_child[0]);
  std::vector<std::string> arguments = {"integrate", "--order", "2"};
  std::vector<char*> argv = make_argv(arguments);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, SHCLIP_CLI_PATH, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(to_child[0]);
  ::close(from_child[1]);
  ASSERT_EQ(spawned, 0);

  std::string pending;
  auto read_line = [&](std::string& line) {
    for (;;) {
      const std::size_t newline = pending.find('\n');
      if (newline != std::string::npos) {
        line = pending.substr(0, newline);
        pending.erase(0, newline + 1);
        return true;
      }
      pollfd poller{from_child[0], POLLIN, 0};
      if (::poll(&poller, 1, 20000) <= 0) return false;  // no answer within 20 s
      char buffer[4096];
      const ssize_t count = ::read(from_child[0], buffer, sizeof(buffer));
      if (count <= 0) return false;
      pending.append(buffer, static_cast<std::size_t>(count));
    }
  };
  for (int i = 0; i < 3; ++i) {
    json q = query(i % 2 ? reversed(kOctant) : kOctant, 0);
    q["id"] = i;
    const std::string text = q.dump() + "\n";
    ASSERT_EQ(::write(to_child[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
    std::string line;
    ASSERT_TRUE(read_line(line)) << "no answer to line " << i << " while stdin is still open";
    const json answer = json::parse(line);
    EXPECT_EQ(answer["id"], i);
    EXPECT_NEAR(answer["basis"][0].get<double>(), (i % 2 ? -1 : 1) * (kPi / 2) * kY00, 1e-14);
  }
  ::close(to_child[1]);
  std::string rest;
  EXPECT_FALSE(read_line(rest));  // end of output after end of input
  ::close(from_child[0]);
  EXPECT_EQ(wait_for_exit(pid), 0);
}

}  // namespace
