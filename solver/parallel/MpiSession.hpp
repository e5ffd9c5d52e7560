#pragma once
// MPI for a run with -parallel: initialised once by the application, finalised when the session ends. The
// communicator spans MPI_COMM_WORLD. Only the main thread calls MPI (TBB's threads work between the calls). A
// build without MPI has the class too: its constructor says so.
#include "parallel/Communicator.hpp"

#include <memory>

namespace sluice {

class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    const Communicator& world() const { return *world_; }

private:
    std::unique_ptr<Communicator> world_;
};

} // namespace sluice
