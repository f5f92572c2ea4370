#include "mdesc/trace/writer.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iterator>
#include <nlohmann/json.hpp>

namespace mdesc::trace {
namespace {

// Shortest text that reads back to the same double; -0 as 0; non-finite as null.
void put_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  if (x == 0.0) x = 0.0;
  fmt::format_to(std::back_inserter(out), "{}", x);
}

void put_array(std::string& out, const double* v, int n) {
  out += '[';
  for (int k = 0; k < n; ++k) {
    if (k) out += ',';
    put_number(out, v[k]);
  }
  out += ']';
}

// Invalid UTF-8 (which the readers reject, but a caller may build a record from anything)
// becomes U+FFFD instead of an exception out of a writer that reports errors as values.
void put_string(std::string& out, const std::string& s) {
  out += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

std::string format_header(const TraceHeader& h) {
  std::string out = fmt::format("{{\"mdesc_trace\":{}", h.version);
  if (h.world) {
    out += ",\"world\":";
    put_string(out, *h.world);
  }
  if (h.period) {
    out += ",\"period\":";
    put_number(out, *h.period);
  }
  out += '}';
  return out;
}

std::string format_record(const TraceRecord& r) {
  std::string out = "{\"t\":";
  put_number(out, r.t);
  if (r.has_sample) {
    out += ",\"position\":";
    put_array(out, r.position_W.data(), 3);
    out += ",\"linear\":";
    put_array(out, r.linear_W.data(), 3);
    if (r.angular_W) {
      out += ",\"angular\":";
      put_array(out, r.angular_W->data(), 3);
    }
    if (r.orientation_W) {
      out += ",\"orientation\":";
      put_array(out, r.orientation_W->coeffs().data(), 4);  // Eigen stores x, y, z, w
    }
  }
  if (r.label_change == LabelChange::kNull) out += ",\"label\":null";
  if (r.label_change == LabelChange::kAction) {
    out += ",\"label\":";
    put_string(out, r.label);
  }
  if (r.event) fmt::format_to(std::back_inserter(out), ",\"event\":\"{}\"", event_name(*r.event));
  if (r.commit) {
    out += ",\"commit\":";
    put_string(out, *r.commit);
  }
  if (!r.objects.empty()) {
    // Grouped by object, one key per object and attribute (sorted, as the reader lists them).
    nlohmann::json objects = nlohmann::json::object();
    for (const auto& u : r.objects)
      objects[u.object][u.attribute] = descriptor::attribute_to_json(u.value);
    out += ",\"objects\":" + objects.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  out += '}';
  return out;
}

bool TraceWriter::write_header(const TraceHeader& h) {
  line_ = format_header(h);
  return emit();
}

bool TraceWriter::write(const TraceRecord& r) {
  line_ = format_record(r);
  return emit();
}

bool TraceWriter::emit() {
  if (!status_) return false;
  line_ += '\n';
  if (file_) {
    // One write per line, pushed to the kernel at once.
    if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size() ||
        std::fflush(file_) != 0) {
      status_ = diag::failure(diag::DiagId::FileUnavailable,
                              fmt::format("cannot write the trace: {}", std::strerror(errno)));
      return false;
    }
  } else if (out_) {
    out_->write(line_.data(), static_cast<std::streamsize>(line_.size()));
    out_->flush();
    if (!*out_) {
      status_ = diag::failure(diag::DiagId::FileUnavailable,
                              "cannot write the trace: the output stream failed");
      return false;
    }
  }
  ++lines_;
  return true;
}

}  // namespace mdesc::trace
