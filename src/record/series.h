// The per-tick time series of a run: named columns (names carry units), rows appended once per
// tick into storage reserved at configure time.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace fb {

class Series {
 public:
  Series() = default;
  Series(std::vector<std::string> names, std::size_t reserve_rows);

  // Appends one row of names().size() values. Allocates nothing while within the reserve.
  void AddRow(const double* values);

  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return names_.empty() ? 0 : data_.size() / names_.size(); }
  std::size_t cols() const { return names_.size(); }
  double At(std::size_t row, std::size_t col) const { return data_[row * names_.size() + col]; }
  // Index of a column; throws std::out_of_range for an unknown name.
  std::size_t Index(const std::string& name) const;
  std::vector<double> Column(const std::string& name) const;

  // CSV with a header row; numbers as %.10g, so the same run gives the same bytes.
  std::string ToCsv() const;
  // The same bytes as ToCsv(), handed to sink in pieces of at most about buffer_bytes: the
  // text of a long series is never held whole (timeseries.csv is written this way).
  static constexpr std::size_t kCsvBufferBytes = 1 << 20;
  void WriteCsv(const std::function<void(const char* data, std::size_t n)>& sink,
                std::size_t buffer_bytes = kCsvBufferBytes) const;

 private:
  std::vector<std::string> names_;
  std::vector<double> data_;
};

}  // namespace fb
