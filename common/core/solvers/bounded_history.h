// A solver's history, bounded (course steps 7 and 9: the measure against the steps): every step
// is kept up to maxRecords, then every other one, then every fourth, and so on, so a run of 1e8
// sweeps keeps at most maxRecords lines spaced evenly over the whole run.
#pragma once

#include <cstddef>
#include <vector>

namespace rad {

template <class Record> class BoundedHistory {
  public:
    static constexpr size_t maxRecords = 4096; // lines kept, at most

    // After one more step: kept when the step count is a multiple of the current stride.
    void add(const Record& r) {
        ++steps_;
        if (steps_ % stride_ != 0) return;
        records_.push_back(r);
        if (records_.size() < maxRecords) return;
        // Thin: keep the steps that are multiples of twice the stride (records 2, 4, 6, ...)
        size_t k = 0;
        for (size_t i = 1; i < records_.size(); i += 2) records_[k++] = records_[i];
        records_.resize(k);
        stride_ *= 2;
    }
    long steps() const { return steps_; }   // every step, kept or not
    long stride() const { return stride_; } // steps between two records kept
    const std::vector<Record>& records() const { return records_; }

  private:
    std::vector<Record> records_;
    long steps_ = 0;
    long stride_ = 1;
};

} // namespace rad
