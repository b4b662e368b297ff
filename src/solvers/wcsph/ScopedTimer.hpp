#pragma once
/// \file ScopedTimer.hpp
/// \brief Adds the wall-clock seconds of a scope to a counter.

#include <omp.h>

namespace wcsph::solvers {

class ScopedTimer {
public:
    explicit ScopedTimer(double& total) : total_(total), start_(omp_get_wtime()) {}
    ~ScopedTimer() { total_ += omp_get_wtime() - start_; }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    double& total_;
    double start_;
};

} // namespace wcsph::solvers
