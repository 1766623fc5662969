// Rows of form factors computed earlier, handed to a solver as if computed now. A demo that
// builds F one row per frame (to show the progress) records each row here, then assembles the
// RadiositySystem from the recording instead of rendering every hemicube a second time.
#pragma once

#include "core/formfactors/formfactor_row.h"

#include <string>
#include <vector>

namespace rad {

class RecordedRows : public FormFactorRow {
  public:
    // Rows of element shooters, row i for element i (as RadiositySystem asks for them).
    RecordedRows(std::vector<std::vector<double>> rows, size_t receiverCount, std::string source)
        : rows_(std::move(rows)), receivers_(receiverCount), source_(std::move(source)) {}

    size_t receiverCount() const override { return receivers_; }
    // The row of the element the shooter stands for: its first skipped receiver (the element
    // itself, as RadiositySystem sets it). Throws std::out_of_range for any other shooter.
    void computeRow(const Shooter& shooter, std::vector<double>& row) override;
    const char* name() const override { return source_.c_str(); }

  private:
    std::vector<std::vector<double>> rows_;
    size_t receivers_;
    std::string source_;
};

} // namespace rad
