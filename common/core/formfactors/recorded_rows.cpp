#include "core/formfactors/recorded_rows.h"

#include <stdexcept>

namespace rad {

void RecordedRows::computeRow(const Shooter& shooter, std::vector<double>& row) {
    if (shooter.skipReceivers.empty() || shooter.skipReceivers[0] < 0 ||
        size_t(shooter.skipReceivers[0]) >= rows_.size())
        throw std::out_of_range("RecordedRows: no recorded row for this shooter");
    row = rows_[size_t(shooter.skipReceivers[0])];
    row.resize(receivers_, 0.0);
}

} // namespace rad
