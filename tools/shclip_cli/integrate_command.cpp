#include "integrate_command.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <optional>
#include <vector>

#include "line_reader.h"
#include "output_writer.h"
#include "query_parser.h"
#include "result_formatter.h"
#include "shclip/spherical_harmonics.h"

namespace shclip::cli {
namespace {

// A line longer than this is answered with an error and skipped (an order-40 query with 1,600
// coefficients is about 40 kB).
constexpr std::size_t kMaxLineLength = std::size_t(16) << 20;

std::optional<int> parse_order_value(std::string_view text) {
  int value = 0;
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (status != std::errc() || end != text.data() + text.size()) return std::nullopt;
  if (value < 1 || value > kMaxOrder) return std::nullopt;
  return value;
}

// One output line of a batch, in input order: a parsed query (index into the batch) or an error
// found while parsing.
struct LineSlot {
  int query_index = -1;
  std::optional<std::string> id_json;
  std::string error;
};

class IntegrateLoop {
 public:
  IntegrateLoop(QueryBackend& backend, const IntegrateOptions& options)
      : backend_(backend),
        precision_(options.backend.precision),
        batch_size_(backend.preferred_batch_size() > 0 ? backend.preferred_batch_size() : 1),
        reader_(STDIN_FILENO, kMaxLineLength),
        writer_(STDOUT_FILENO) {
    defaults_.order = options.default_order;
    queries_.resize(batch_size_);
    results_.resize(batch_size_);
    slots_.reserve(batch_size_);
  }

  int run() {
    std::string_view line;
    for (;;) {
      const LineReader::Next next = reader_.next(line);
      if (next == LineReader::Next::none) {
        // Answer everything read so far before waiting for more input.
        answer_batch();
        if (reader_.at_end()) break;
        reader_.fill();
        continue;
      }
      if (next == LineReader::Next::too_long) {
        add_error(std::nullopt, "line longer than " + std::to_string(kMaxLineLength) + " bytes");
      } else if (!is_blank_line(line)) {
        Query& query = queries_[query_count_];
        if (parse_query(line, defaults_, query, parse_error_)) {
          slots_.push_back({static_cast<int>(query_count_), std::nullopt, {}});
          ++query_count_;
        } else {
          add_error(std::move(query.id_json), parse_error_);
        }
      }
      if (query_count_ == batch_size_ || slots_.size() >= 4 * batch_size_) answer_batch();
    }
    writer_.flush();
    return any_failed_ ? 1 : 0;
  }

 private:
  void add_error(std::optional<std::string> id_json, const std::string& message) {
    slots_.push_back({-1, std::move(id_json), message});
  }

  void answer_batch() {
    if (slots_.empty()) return;
    if (query_count_ > 0)
      backend_.run(std::span<const Query>(queries_.data(), query_count_),
                   std::span<QueryResult>(results_.data(), query_count_));
    std::string& out = writer_.buffer();
    for (const LineSlot& slot : slots_) {
      if (slot.query_index < 0) {
        append_error_line(out, slot.id_json, slot.error);
        any_failed_ = true;
      } else {
        const Query& query = queries_[slot.query_index];
        const QueryResult& result = results_[slot.query_index];
        if (result.error.empty()) {
          append_result_line(out, query.id_json, result, precision_);
        } else {
          append_error_line(out, query.id_json, result.error);
          any_failed_ = true;
        }
      }
      if (writer_.is_terminal()) writer_.flush();
    }
    writer_.flush();
    slots_.clear();
    query_count_ = 0;
  }

  QueryBackend& backend_;
  Precision precision_;
  std::size_t batch_size_;
  QueryDefaults defaults_;
  LineReader reader_;
  OutputWriter writer_;
  std::vector<Query> queries_;
  std::vector<QueryResult> results_;
  std::vector<LineSlot> slots_;
  std::size_t query_count_ = 0;
  std::string parse_error_;
  bool any_failed_ = false;
};

}  // namespace

ArgumentsOutcome parse_integrate_arguments(std::span<const std::string_view> arguments,
                                           IntegrateOptions& options, std::string& error) {
  bool precision_given = false;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    std::string_view argument = arguments[i];
    if (argument == "-h" || argument == "--help") return ArgumentsOutcome::help;
    if (!argument.starts_with("--")) {
      error = "unexpected argument '" + std::string(argument) + "'";
      return ArgumentsOutcome::usage_error;
    }
    // --name value or --name=value.
    std::string_view name = argument, value;
    bool has_value = false;
    if (const std::size_t equals = argument.find('='); equals != std::string_view::npos) {
      name = argument.substr(0, equals);
      value = argument.substr(equals + 1);
      has_value = true;
    }
    if (name != "--order" && name != "--precision" && name != "--method" && name != "--backend") {
      error = "unknown option '" + std::string(name) + "'";
      return ArgumentsOutcome::usage_error;
    }
    if (!has_value) {
      if (i + 1 == arguments.size()) {
        error = "option " + std::string(name) + " needs a value";
        return ArgumentsOutcome::usage_error;
      }
      value = arguments[++i];
    }
    std::string quoted;  // (appended piecewise: GCC 12 warns falsely on "'" + std::string)
    quoted.append(1, '\'').append(value).append(1, '\'');
    if (name == "--order") {
      const std::optional<int> order = parse_order_value(value);
      if (!order) {
        error = "--order must be an integer in 1.." + std::to_string(kMaxOrder) + ", got " + quoted;
        return ArgumentsOutcome::usage_error;
      }
      options.default_order = *order;
    } else if (name == "--precision") {
      const std::optional<Precision> precision = parse_precision(value);
      if (!precision) {
        error = "--precision must be float or double, got " + quoted;
        return ArgumentsOutcome::usage_error;
      }
      options.backend.precision = *precision;
      precision_given = true;
    } else if (name == "--method") {
      const std::optional<IntegrationMethod> method = parse_integration_method(value);
      if (!method) {
        error = "--method must be legendre or zhf, got " + quoted;
        return ArgumentsOutcome::usage_error;
      }
      options.backend.method = *method;
    } else {
      const std::optional<BackendKind> kind = parse_backend_kind(value);
      if (!kind) {
        error = "--backend must be cpu, gl or vulkan, got " + quoted;
        return ArgumentsOutcome::usage_error;
      }
      options.backend.kind = *kind;
    }
  }
  // The GPU backends compute in float: that is their default (an explicit double is refused).
  if (!precision_given && options.backend.kind != BackendKind::cpu) options.backend.precision = Precision::single;
  return ArgumentsOutcome::run;
}

int run_integrate(const IntegrateOptions& options) {
  std::string error;
  const std::unique_ptr<QueryBackend> backend = make_query_backend(options.backend, error);
  if (!backend) {
    std::fprintf(stderr, "shclip integrate: %s\n", error.c_str());
    return 2;
  }
  IntegrateLoop loop(*backend, options);
  return loop.run();
}

}  // namespace shclip::cli
