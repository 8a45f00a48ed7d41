#include "neuroloop/core/memory_budget.hpp"

#include <unistd.h>

#include <fmt/format.h>

namespace neuroloop::core {

namespace {
double physical_bytes() { return static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE)); }
}  // namespace

double memory_budget_bytes() { return physical_bytes() / 2; }

std::string human_bytes(double bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    std::size_t u = 0;
    for (; bytes >= 1024 && u + 1 < std::size(units); ++u) bytes /= 1024;
    return fmt::format("{:.3g} {}", bytes, units[u]);
}

void reserve_memory(double& total, double bytes, const source_loc& loc, const std::string& what) {
    total += bytes;
    const double budget = memory_budget_bytes();
    if (total <= budget) return;
    throw input_error(loc,
                      fmt::format("{} needs about {} of memory ({} for the brain so far), more than the {} a brain may take here", what,
                                  human_bytes(bytes), human_bytes(total), human_bytes(budget)),
                      fmt::format("a smaller network; a brain may take half of this machine's {}", human_bytes(physical_bytes())));
}

}  // namespace neuroloop::core
