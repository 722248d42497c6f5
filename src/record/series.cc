#include "record/series.h"

#include <cstdio>
#include <stdexcept>

namespace fb {

Series::Series(std::vector<std::string> names, std::size_t reserve_rows)
    : names_(std::move(names)) {
  data_.reserve(reserve_rows * names_.size());
}

void Series::AddRow(const double* values) {
  data_.insert(data_.end(), values, values + names_.size());
}

std::size_t Series::Index(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  throw std::out_of_range("no column named " + name);
}

std::vector<double> Series::Column(const std::string& name) const {
  const std::size_t c = Index(name);
  std::vector<double> out(rows());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = At(r, c);
  return out;
}

std::string Series::ToCsv() const {
  std::string out;
  out.reserve(rows() * cols() * 14 + 256);
  WriteCsv([&out](const char* data, std::size_t n) { out.append(data, n); },
           rows() * cols() * 14 + 256);
  return out;
}

void Series::WriteCsv(const std::function<void(const char*, std::size_t)>& sink,
                      std::size_t buffer_bytes) const {
  std::string out;
  out.reserve(buffer_bytes + 64);
  for (std::size_t c = 0; c < cols(); ++c) out += (c ? "," : "") + names_[c];
  out += '\n';
  char buf[32];
  for (std::size_t r = 0; r < rows(); ++r) {
    for (std::size_t c = 0; c < cols(); ++c) {
      const int n = std::snprintf(buf, sizeof(buf), "%.10g", At(r, c));
      if (c) out += ',';
      out.append(buf, static_cast<std::size_t>(n));
    }
    out += '\n';
    if (out.size() >= buffer_bytes) {
      sink(out.data(), out.size());
      out.clear();
    }
  }
  if (!out.empty()) sink(out.data(), out.size());
}

}  // namespace fb
