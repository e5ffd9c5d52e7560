// A build without MPI (SLUICE_MPI off, or Open MPI and Zoltan not found): -parallel says what is missing.
#include "parallel/Decomposition.hpp"
#include "parallel/MpiSession.hpp"

#include <stdexcept>

namespace sluice {

namespace {
const char* missing = "-parallel: this build of Sluice has no MPI; install libopenmpi-dev, openmpi-bin and "
                      "libtrilinos-zoltan-dev and configure again (SLUICE_MPI=ON)";
}

MpiSession::MpiSession(int&, char**&) { throw std::invalid_argument(missing); }
MpiSession::~MpiSession() = default;

template <int D>
std::unique_ptr<Decomposition<D>> makeDecomposition(const Communicator&, const Box<D>&, const DecomposeParDict&) {
    throw std::invalid_argument(missing);
}

template std::unique_ptr<Decomposition<2>> makeDecomposition<2>(const Communicator&, const Box<2>&,
                                                                const DecomposeParDict&);
template std::unique_ptr<Decomposition<3>> makeDecomposition<3>(const Communicator&, const Box<3>&,
                                                                const DecomposeParDict&);

} // namespace sluice
