#pragma once
/// \file MpiCommunicator.hpp
/// \brief parallel::Communicator over MPI (the C API of OpenMPI from the Debian packages),
/// and the MPI session of a process: MPI_Init_thread (funneled: OpenMP threads inside a
/// rank never call MPI) and MPI_Finalize, or MPI_Abort when the process stops on an error
/// that other ranks may not have seen.

#include "parallel/Communicator.hpp"

namespace wcsph::parallel {

class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    /// End every rank of the job at once (a rank stopping alone would leave the others
    /// waiting for its messages).
    [[noreturn]] static void abort(int code);
};

class MpiCommunicator final : public Communicator {
public:
    MpiCommunicator();
    int rank() const override { return rank_; }
    int size() const override { return size_; }
    void exchange(const std::vector<char>& toLeft, const std::vector<char>& toRight,
                  std::vector<char>& fromLeft, std::vector<char>& fromRight) override;
    void maxAll(double* v, int n) override;
    void minAll(double* v, int n) override;
    void sumAll(double* v, int n) override;
    void barrier() override;

private:
    int rank_ = 0;
    int size_ = 1;
};

} // namespace wcsph::parallel
