#pragma once
/// \file Communicator.hpp
/// \brief The messages a slab decomposition needs, whatever carries them: MPI
/// (parallel/mpi/MpiCommunicator.hpp, built when MPI is found) or, for tests, anything
/// else that implements these calls. Every call is collective over the processors.

#include <cstdint>
#include <vector>

namespace wcsph::parallel {

class Communicator {
public:
    virtual ~Communicator() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /// Send 'toLeft' to processor rank - 1 and 'toRight' to rank + 1 (ignored at the ends of
    /// the line of slabs) and receive what they send this processor.
    virtual void exchange(const std::vector<char>& toLeft, const std::vector<char>& toRight,
                          std::vector<char>& fromLeft, std::vector<char>& fromRight) = 0;
    /// In place, element by element, over all processors.
    virtual void maxAll(double* v, int n) = 0;
    virtual void minAll(double* v, int n) = 0;
    virtual void sumAll(double* v, int n) = 0;
    virtual void barrier() = 0;
};

} // namespace wcsph::parallel
