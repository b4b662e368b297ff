#include "parallel/mpi/MpiCommunicator.hpp"

#include "core/Error.hpp"

#include <mpi.h>

#include <limits>
#include <string>

namespace wcsph::parallel {

namespace {

void check(int rc, const char* what) {
    if (rc != MPI_SUCCESS) {
        char text[MPI_MAX_ERROR_STRING];
        int len = 0;
        MPI_Error_string(rc, text, &len);
        throw Error(std::string("MPI: ") + what + ": " + std::string(text, len));
    }
}

} // namespace

MpiSession::MpiSession() {
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    // Errors come back as codes (then Error), not as MPI's own abort.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
}

MpiSession::~MpiSession() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) {
        MPI_Finalize();
    }
}

void MpiSession::abort(int code) {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort(); // not reached
}

MpiCommunicator::MpiCommunicator() {
    check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
    check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

void MpiCommunicator::exchange(const std::vector<char>& toLeft, const std::vector<char>& toRight,
                               std::vector<char>& fromLeft, std::vector<char>& fromRight) {
    const int left = rank_ > 0 ? rank_ - 1 : MPI_PROC_NULL;
    const int right = rank_ + 1 < size_ ? rank_ + 1 : MPI_PROC_NULL;
    // Sizes first, then the bytes (one message each way and side).
    long long sizesOut[2] = {static_cast<long long>(toLeft.size()),
                             static_cast<long long>(toRight.size())};
    long long sizesIn[2] = {0, 0};
    MPI_Request req[4];
    check(MPI_Irecv(&sizesIn[0], 1, MPI_LONG_LONG, left, 1, MPI_COMM_WORLD, &req[0]), "MPI_Irecv");
    check(MPI_Irecv(&sizesIn[1], 1, MPI_LONG_LONG, right, 0, MPI_COMM_WORLD, &req[1]), "MPI_Irecv");
    check(MPI_Isend(&sizesOut[0], 1, MPI_LONG_LONG, left, 0, MPI_COMM_WORLD, &req[2]), "MPI_Isend");
    check(MPI_Isend(&sizesOut[1], 1, MPI_LONG_LONG, right, 1, MPI_COMM_WORLD, &req[3]), "MPI_Isend");
    check(MPI_Waitall(4, req, MPI_STATUSES_IGNORE), "MPI_Waitall");
    for (const long long s : {sizesIn[0], sizesIn[1], sizesOut[0], sizesOut[1]}) {
        if (s < 0 || s > std::numeric_limits<int>::max()) {
            throw Error("MPI: a message of " + std::to_string(s) + " bytes (over 2 GiB)");
        }
    }
    fromLeft.resize(static_cast<std::size_t>(sizesIn[0]));
    fromRight.resize(static_cast<std::size_t>(sizesIn[1]));
    check(MPI_Irecv(fromLeft.data(), static_cast<int>(sizesIn[0]), MPI_BYTE, left, 3,
                    MPI_COMM_WORLD, &req[0]),
          "MPI_Irecv");
    check(MPI_Irecv(fromRight.data(), static_cast<int>(sizesIn[1]), MPI_BYTE, right, 2,
                    MPI_COMM_WORLD, &req[1]),
          "MPI_Irecv");
    check(MPI_Isend(toLeft.data(), static_cast<int>(sizesOut[0]), MPI_BYTE, left, 2,
                    MPI_COMM_WORLD, &req[2]),
          "MPI_Isend");
    check(MPI_Isend(toRight.data(), static_cast<int>(sizesOut[1]), MPI_BYTE, right, 3,
                    MPI_COMM_WORLD, &req[3]),
          "MPI_Isend");
    check(MPI_Waitall(4, req, MPI_STATUSES_IGNORE), "MPI_Waitall");
}

void MpiCommunicator::maxAll(double* v, int n) {
    check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
}
void MpiCommunicator::minAll(double* v, int n) {
    check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "MPI_Allreduce");
}
void MpiCommunicator::sumAll(double* v, int n) {
    check(MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD), "MPI_Allreduce");
}
void MpiCommunicator::barrier() { check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

} // namespace wcsph::parallel
