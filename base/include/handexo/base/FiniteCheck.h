#pragma once
/// \file
/// Where a result stops being a number: the checks run on every table and summary before it is
/// written (a NaN or an infinity in timeseries.csv, cycles.csv, summary.json or
/// session_summary.json is either explained by the run or refused).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "handexo/base/Table.h"

namespace handexo {

/// A column's first non-finite value.
struct NonFinite {
    std::string column;
    std::size_t row = 0;  ///< 0-based
    double value = 0;
    std::size_t count = 0;  ///< of the column's values
};

/// Every column of `table` holding a non-finite value, in column order.
std::vector<NonFinite> findNonFinite(const Table& table);

/// The keys (nested ones joined by '.', list items as [i]) of every non-finite number in `j`,
/// counting a null where a number belongs (nlohmann writes NaN as null) when `nullIsNumber`.
std::vector<std::string> findNonFinite(const nlohmann::json& j, bool nullIsNumber = true);

}  // namespace handexo
