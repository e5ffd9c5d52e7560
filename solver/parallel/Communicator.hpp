#pragma once
// The processes of a run and what the solver reduces over them: the time step's speeds, the stability monitors,
// the decisions every process must take alike (a stop, a write). A serial run has one process; its reductions are
// the identity, and it calls none of them (Simulation and TimeLoop hold no communicator then).
#include <cstdint>
#include <string>
#include <vector>

namespace sluice {

class Communicator {
public:
    virtual ~Communicator() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    bool root() const { return rank() == 0; }
    virtual double max(double value) const = 0;
    // The maximum of each of `n` values, in place: several reductions in one message.
    virtual void max(double* values, int n) const = 0;
    virtual double min(double value) const = 0;
    virtual std::int64_t sum(std::int64_t value) const = 0;
    virtual double sum(double value) const = 0;
    // True where any process says true.
    virtual bool any(bool value) const = 0;
    // The root's value, on every process.
    virtual double broadcast(double value) const = 0;
    // Every process's `values`, one after the other in the order of the ranks, on every process.
    virtual std::vector<double> gatherAll(const std::vector<double>& values) const = 0;
    // The message of the lowest process that has one, on the root; empty elsewhere and where none has one.
    virtual std::string firstMessage(const std::string& message) const = 0;
    // Ends every process of the run at once: for a failure that one process meets alone.
    [[noreturn]] virtual void abort(int status) const = 0;
    // The seconds this process has spent in the calls above, its waits for the others included.
    virtual double seconds() const = 0;
};

} // namespace sluice
