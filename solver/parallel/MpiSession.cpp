#include "parallel/MpiSession.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace sluice {

namespace {

class MpiCommunicator final : public Communicator {
    // Adds the seconds of its scope to the communicator's.
    class Timed {
    public:
        explicit Timed(double& seconds) : seconds_(seconds) {}
        ~Timed() { seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

    private:
        double& seconds_;
        std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    };

public:
    int rank() const override { return rank_; }
    int size() const override { return size_; }
    double max(double v) const override { return reduce(v, MPI_MAX); }
    void max(double* values, int n) const override {
        const Timed timed(seconds_);
        MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    }
    double min(double v) const override { return reduce(v, MPI_MIN); }
    double sum(double v) const override { return reduce(v, MPI_SUM); }
    std::int64_t sum(std::int64_t v) const override {
        const Timed timed(seconds_);
        std::int64_t out = 0;
        MPI_Allreduce(&v, &out, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
        return out;
    }
    bool any(bool v) const override {
        const Timed timed(seconds_);
        int in = v, out = 0;
        MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
        return out != 0;
    }
    double broadcast(double v) const override {
        const Timed timed(seconds_);
        MPI_Bcast(&v, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
        return v;
    }
    std::vector<double> gatherAll(const std::vector<double>& values) const override {
        const Timed timed(seconds_);
        const int mine = static_cast<int>(values.size());
        std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_), 0);
        MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
        for (std::size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
        std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
        MPI_Allgatherv(values.data(), mine, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                       MPI_COMM_WORLD);
        return all;
    }
    std::string firstMessage(const std::string& message) const override {
        const Timed timed(seconds_);
        // The lowest process with a message sends it to the root.
        const int mine = message.empty() ? size_ : rank_;
        int first = 0;
        MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
        if (first == size_) return {};
        if (first == 0) return rank_ == 0 ? message : std::string{};
        if (rank_ == first) {
            MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, 0, MPI_COMM_WORLD);
            return {};
        }
        if (rank_ != 0) return {};
        MPI_Status status;
        MPI_Probe(first, 0, MPI_COMM_WORLD, &status);
        int count = 0;
        MPI_Get_count(&status, MPI_CHAR, &count);
        std::string out(static_cast<std::size_t>(count), '\0');
        MPI_Recv(out.data(), count, MPI_CHAR, first, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        return out;
    }
    double seconds() const override { return seconds_; }
    [[noreturn]] void abort(int status) const override {
        MPI_Abort(MPI_COMM_WORLD, status);
        std::abort();
    }

    MpiCommunicator() {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }

private:
    double reduce(double v, MPI_Op op) const {
        const Timed timed(seconds_);
        double out = 0;
        MPI_Allreduce(&v, &out, 1, MPI_DOUBLE, op, MPI_COMM_WORLD);
        return out;
    }
    int rank_ = 0, size_ = 1;
    mutable double seconds_ = 0;
};

} // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("MPI does not support threads (MPI_THREAD_FUNNELED)");
    world_ = std::make_unique<MpiCommunicator>();
}

MpiSession::~MpiSession() {
    world_.reset();
    MPI_Finalize();
}

} // namespace sluice
