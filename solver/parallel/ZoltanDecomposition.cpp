// Recursive coordinate bisection (Zoltan's RCB): each process's region is a box of the cut tree, so that owning a
// point is a descent of the tree (Zoltan_LB_Point_PP_Assign) and the processes a particle is a ghost for are the
// boxes its reach overlaps (Zoltan_LB_Box_PP_Assign). RCB rather than a Hilbert curve: its regions are boxes,
// whose halo is a thin shell (surface against volume), and a repartition from the kept cuts (RCB_REUSE) moves few
// particles. Particles travel as their arrays' bytes, array by array, in messages between the processes that
// exchange them only.
#include "parallel/Balance.hpp"
#include "parallel/Decomposition.hpp"

#include <mpi.h>
#include <zoltan.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <type_traits>

namespace sluice {

namespace {

constexpr unsigned everyArray = ~0u;   // a whole particle: migration, new ghosts, gathering

// Calls f(array) for the arrays of `fields`: every array for everyArray, else the fields a pass reads.
template <int D, class P, class F> void forFields(P& particles, unsigned fields, F&& f) {
    if (fields == everyArray) return particles.forEachArray(f);
    if (fields & ghostPositions) f(particles.pos);
    if (fields & ghostVelocities) f(particles.vel);
    if (fields & ghostDensities) f(particles.rho), f(particles.p);
}

template <int D> std::size_t bytesPerParticle(unsigned fields) {
    Particles<D> none;
    std::size_t bytes = 0;
    forFields<D>(none, fields, [&](auto& a) { bytes += sizeof(typename std::decay_t<decltype(a)>::value_type); });
    return bytes;
}

// The fields of particles `index`, which lists them destination by destination (`count` each), array by array,
// into `buffer`.
template <int D>
void pack(const Particles<D>& P, const std::vector<std::uint32_t>& index, const std::vector<int>& count,
          unsigned fields, std::vector<char>& buffer) {
    buffer.resize(index.size() * bytesPerParticle<D>(fields));
    char* out = buffer.data();
    std::size_t first = 0;
    for (const int n : count) {
        forFields<D>(P, fields, [&](const auto& a) {
            constexpr std::size_t size = sizeof(typename std::decay_t<decltype(a)>::value_type);
            for (std::size_t m = first; m < first + static_cast<std::size_t>(n); ++m, out += size)
                std::memcpy(out, &a[index[m]], size);
        });
        first += static_cast<std::size_t>(n);
    }
}

// The inverse of pack: the particles of source after source (`count` each) into P from `at` on.
template <int D>
void unpack(Particles<D>& P, const char* in, const std::vector<int>& count, std::size_t at, unsigned fields) {
    for (const int n : count) {
        forFields<D>(P, fields, [&](auto& a) {
            constexpr std::size_t size = sizeof(typename std::decay_t<decltype(a)>::value_type);
            for (std::size_t m = at; m < at + static_cast<std::size_t>(n); ++m, in += size) std::memcpy(static_cast<void*>(&a[m]), in, size);
        });
        at += static_cast<std::size_t>(n);
    }
}

// Keeps particles `which`, in that order.
template <int D> void select(Particles<D>& P, const std::vector<std::uint32_t>& which) {
    P.forEachArray([&](auto& a) {
        std::decay_t<decltype(a)> kept(which.size());
        for (std::size_t m = 0; m < which.size(); ++m) kept[m] = a[which[m]];
        a.swap(kept);
    });
}

// Particles [0, n) with the fluid first, in their order: the layout Particles asks for.
template <int D> void fluidFirst(Particles<D>& P, std::size_t n) {
    std::vector<std::uint32_t> order;
    order.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        if (P.kind[i] == Kind::fluid) order.push_back(static_cast<std::uint32_t>(i));
    P.nFluid = order.size();
    for (std::size_t i = 0; i < n; ++i)
        if (P.kind[i] != Kind::fluid) order.push_back(static_cast<std::uint32_t>(i));
    select(P, order);
    P.nGhost = 0;
}

template <int D> void copyParticle(Particles<D>& P, std::size_t from, std::size_t to) {
    P.forEachArray([&](auto& a) { a[to] = a[from]; });
}

// Compacts the particles of [first, end) that are not `gone` into [first, result), filling each hole with a
// particle from the end of the range.
template <int D>
std::size_t compact(Particles<D>& P, const std::vector<char>& gone, std::size_t first, std::size_t end) {
    for (std::size_t i = first; i < end; ++i) {
        if (!gone[i]) continue;
        while (end > i + 1 && gone[end - 1]) --end;
        if (--end > i) copyParticle(P, end, i);
    }
    return end;
}

// Removes the particles marked `gone` and adds the `arrived` ones packed in `in`, the fluid first: a particle that
// stays keeps its slot unless it fills a hole, so that the few particles that cross a region's faces in a step cost
// a few moves, not a copy of every array.
template <int D>
void replace(Particles<D>& P, const std::vector<char>& gone, const std::vector<int>& arrived, const char* in) {
    const std::size_t wallsFrom = P.nFluid, n = P.size();
    const auto count = static_cast<std::size_t>(std::accumulate(arrived.begin(), arrived.end(), 0));
    const std::size_t fluid = compact(P, gone, 0, P.nFluid);
    const std::size_t walls = compact(P, gone, wallsFrom, n) - wallsFrom;
    // The arrivals are unpacked past every slot the moves below touch, then moved to theirs.
    P.resize(n + count);
    unpack(P, in, arrived, n, everyArray);
    const auto arrivedFluid = static_cast<std::size_t>(std::count(P.kind.begin() + static_cast<long>(n), P.kind.end(), Kind::fluid));
    const std::size_t wallsTo = fluid + arrivedFluid, size = wallsTo + walls + (count - arrivedFluid);
    const std::size_t parked = std::max(n, size);
    if (parked > n) {
        P.resize(parked + count);
        for (std::size_t k = count; k-- > 0;) copyParticle(P, n + k, parked + k);
    }
    // The walls kept move from [wallsFrom, +walls) to [wallsTo, +walls): only those outside the overlap.
    if (wallsTo > wallsFrom)
        for (std::size_t k = 0, m = std::min(wallsTo - wallsFrom, walls); k < m; ++k)
            copyParticle(P, wallsFrom + k, std::max(wallsTo, wallsFrom + walls) + k);
    else
        for (std::size_t k = 0, m = std::min(wallsFrom - wallsTo, walls); k < m; ++k)
            copyParticle(P, std::max(wallsTo + walls, wallsFrom) + k, wallsTo + k);
    std::size_t f = fluid, w = wallsTo + walls;
    for (std::size_t k = 0; k < count; ++k) copyParticle(P, parked + k, P.kind[parked + k] == Kind::fluid ? f++ : w++);
    P.resize(size);
    P.nFluid = wallsTo;
    P.nGhost = 0;
}

std::vector<int> displacements(const std::vector<int>& count) {
    std::vector<int> displ(count.size() + 1, 0);
    for (std::size_t r = 0; r < count.size(); ++r) displ[r + 1] = displ[r] + count[r];
    return displ;
}

std::vector<int> scaled(const std::vector<int>& count, std::size_t bytes) {
    std::vector<int> out(count.size());
    for (std::size_t r = 0; r < count.size(); ++r) out[r] = static_cast<int>(static_cast<std::size_t>(count[r]) * bytes);
    return out;
}

template <int D> class ZoltanDecomposition final : public Decomposition<D> {
    using Clock = std::chrono::steady_clock;
    static constexpr int ghostTag = 17, migrationTag = 18;

public:
    ZoltanDecomposition(const Communicator& world, const Box<D>& grid, const DecomposeParDict& options) :
        world_(world), grid_(grid), balance_(options.balance), tolerance_(options.imbalanceTolerance) {
        float version = 0;
        if (Zoltan_Initialize(0, nullptr, &version) != ZOLTAN_OK) throw std::runtime_error("Zoltan_Initialize failed");
        zz_ = Zoltan_Create(MPI_COMM_WORLD);
        for (const auto& [key, value] : {std::pair{"DEBUG_LEVEL", "0"}, {"LB_METHOD", "RCB"}, {"NUM_GID_ENTRIES", "1"},
                                         {"NUM_LID_ENTRIES", "1"}, {"OBJ_WEIGHT_DIM", "1"}, {"RETURN_LISTS", "EXPORT"},
                                         {"KEEP_CUTS", "1"}, {"RCB_REUSE", "1"}, {"IMBALANCE_TOL", "1.01"}})
            Zoltan_Set_Param(zz_, key, value);
        Zoltan_Set_Num_Obj_Fn(zz_, &ZoltanDecomposition::numObjects, this);
        Zoltan_Set_Obj_List_Fn(zz_, &ZoltanDecomposition::objectList, this);
        Zoltan_Set_Num_Geom_Fn(zz_, &ZoltanDecomposition::numGeometry, this);
        Zoltan_Set_Geom_Multi_Fn(zz_, &ZoltanDecomposition::geometry, this);
    }
    ~ZoltanDecomposition() override { Zoltan_Destroy(&zz_); }

    const Communicator& communicator() const override { return world_; }
    Balance balance() const override { return balance_; }
    long partitions() const override { return partitions_; }
    Traffic traffic() const override { return traffic_; }
    double imbalance() const override { return imbalance_; }

    void share(Particles<D>& P) override {
        const std::size_t n = P.size(), r = static_cast<std::size_t>(world_.rank()), s = static_cast<std::size_t>(world_.size());
        std::vector<std::uint32_t> slice;
        for (std::size_t i = r * n / s; i < (r + 1) * n / s; ++i) slice.push_back(static_cast<std::uint32_t>(i));
        select(P, slice);
        fluidFirst(P, P.size());
        partition(P, {}, std::vector<double>(static_cast<std::size_t>(world_.size()), 1.0));
    }

    void migrate(Particles<D>& P, const Workload& work) override {
        const auto start = Clock::now();
        const double reduced = world_.seconds();   // the loads' gather below is the communicator's seconds, not these
        P.resize(P.nOwned());
        P.nGhost = 0;
        const std::vector<double> shares = measureImbalance(P, work);
        if (imbalance_ > tolerance_) {
            partition(P, work.load, shares);   // every particle to the owner of its new region
        } else {
            const int self = world_.rank();
            std::vector<int> destination(P.size(), self);
            for (std::size_t i = 0; i < P.size(); ++i)
                if (!inside(P.pos[i], 0.0)) destination[i] = owner(P.pos[i]);
            send(P, destination);
        }
        traffic_.migrationSeconds +=
            std::chrono::duration<double>(Clock::now() - start).count() - (world_.seconds() - reduced);
    }

    void addGhosts(Particles<D>& P, double reach) override {
        const auto start = Clock::now();
        const int procs = world_.size(), self = world_.rank();
        std::vector<std::vector<std::uint32_t>> to(static_cast<std::size_t>(procs));
        std::vector<int> found(static_cast<std::size_t>(procs));
        std::vector<int> seen(static_cast<std::size_t>(procs), -1), partList(static_cast<std::size_t>(procs));
        for (std::size_t i = 0; i < P.size(); ++i) {
            if (inside(P.pos[i], reach)) continue;
            forEachImage(P.pos[i], reach, [&](const Vec<D>& lo, const Vec<D>& hi) {
                int n = 0, parts = 0;
                std::array<double, 3> a{0, 0, 0}, b{0, 0, 0};
                for (int k = 0; k < D; ++k) a[k] = lo[k], b[k] = hi[k];
                Zoltan_LB_Box_PP_Assign(zz_, a[0], a[1], a[2], b[0], b[1], b[2], found.data(), &n, partList.data(), &parts);
                for (int q = 0; q < n; ++q) {
                    const int r = found[static_cast<std::size_t>(q)];
                    if (r == self || seen[static_cast<std::size_t>(r)] == static_cast<int>(i)) continue;
                    seen[static_cast<std::size_t>(r)] = static_cast<int>(i);
                    to[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
                }
            });
        }
        ghostIndex_.clear();
        ghostCount_.assign(static_cast<std::size_t>(procs), 0);
        for (int r = 0; r < procs; ++r) {
            ghostIndex_.insert(ghostIndex_.end(), to[static_cast<std::size_t>(r)].begin(), to[static_cast<std::size_t>(r)].end());
            ghostCount_[static_cast<std::size_t>(r)] = static_cast<int>(to[static_cast<std::size_t>(r)].size());
        }
        ghostSources_.assign(static_cast<std::size_t>(procs), 0);
        MPI_Alltoall(ghostCount_.data(), 1, MPI_INT, ghostSources_.data(), 1, MPI_INT, MPI_COMM_WORLD);
        const std::size_t owned = P.size();
        std::size_t ghosts = 0;
        for (const int n : ghostSources_) ghosts += static_cast<std::size_t>(n);
        P.resize(owned + ghosts);
        traffic_.ghostSeconds += std::chrono::duration<double>(Clock::now() - start).count();
        exchange(P, owned, everyArray);
        P.nGhost = ghosts;
        traffic_.ghosts += static_cast<double>(ghosts);
        ++traffic_.ghostBuilds;
    }

    void updateGhosts(Particles<D>& P, unsigned fields) override { exchange(P, P.nOwned(), fields); }

    Particles<D> gather(const Particles<D>& P, const std::vector<Region<D>>* within) const override {
        const int procs = world_.size();
        const std::size_t bytes = bytesPerParticle<D>(everyArray);
        auto wanted = [&](const Vec<D>& x) {
            return !within || std::any_of(within->begin(), within->end(), [&](const Region<D>& r) { return r.holds(grid_, x); });
        };
        std::vector<std::uint32_t> index;
        for (std::size_t i = 0; i < P.nOwned(); ++i)
            if (wanted(P.pos[i])) index.push_back(static_cast<std::uint32_t>(i));
        std::vector<char> buffer;
        pack(P, index, {static_cast<int>(index.size())}, everyArray, buffer);
        const int mine = static_cast<int>(index.size());
        std::vector<int> count(static_cast<std::size_t>(procs));
        MPI_Gather(&mine, 1, MPI_INT, count.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
        const std::vector<int> byteCount = scaled(count, bytes), byteDispl = displacements(byteCount);
        std::vector<char> all(world_.root() ? static_cast<std::size_t>(byteDispl.back()) : 0);
        MPI_Gatherv(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, all.data(), byteCount.data(),
                    byteDispl.data(), MPI_BYTE, 0, MPI_COMM_WORLD);
        Particles<D> out;
        if (!world_.root()) return out;
        out.resize(static_cast<std::size_t>(displacements(count).back()));
        unpack(out, all.data(), count, 0, everyArray);
        fluidFirst(out, out.size());
        return out;
    }

private:
    // Sends particle i to process destination[i] where that is not this one, and takes the particles sent here.
    void send(Particles<D>& P, const std::vector<int>& destination) {
        const int procs = world_.size(), self = world_.rank();
        std::vector<int> count(static_cast<std::size_t>(procs), 0);
        for (const int r : destination)
            if (r != self) ++count[static_cast<std::size_t>(r)];
        std::vector<int> cursor = displacements(count);
        std::vector<std::uint32_t> leaving(static_cast<std::size_t>(cursor.back()));
        for (std::size_t i = 0; i < destination.size(); ++i)
            if (destination[i] != self)
                leaving[static_cast<std::size_t>(cursor[static_cast<std::size_t>(destination[i])]++)] = static_cast<std::uint32_t>(i);
        std::vector<int> arriving(static_cast<std::size_t>(procs));
        MPI_Alltoall(count.data(), 1, MPI_INT, arriving.data(), 1, MPI_INT, MPI_COMM_WORLD);
        if (leaving.empty() && std::all_of(arriving.begin(), arriving.end(), [](int n) { return n == 0; }))
            return;   // most steps: nothing to move here, and the layout stays
        const std::size_t bytes = bytesPerParticle<D>(everyArray);
        std::vector<char> out, in;
        pack(P, leaving, count, everyArray, out);
        transfer(out, scaled(count, bytes), scaled(arriving, bytes), migrationTag, in);
        traffic_.migratedBytes += static_cast<double>(out.size());
        std::vector<char> gone(destination.size());
        for (std::size_t i = 0; i < destination.size(); ++i) gone[i] = destination[i] != self;
        replace(P, gone, arriving, in.data());
    }

    // The fields of the ghosts, [first, ...), from the processes that own them, by the plan addGhosts made: a
    // message to and from each neighbouring region only, so that the cost follows the halo, not the process count.
    void exchange(Particles<D>& P, std::size_t first, unsigned fields) {
        const auto start = Clock::now();
        const std::size_t bytes = bytesPerParticle<D>(fields);
        pack(P, ghostIndex_, ghostCount_, fields, ghostsOut_);
        transfer(ghostsOut_, scaled(ghostCount_, bytes), scaled(ghostSources_, bytes), ghostTag, ghostsIn_);
        unpack(P, ghostsIn_.data(), ghostSources_, first, fields);
        traffic_.bytes += static_cast<double>(ghostsOut_.size());
        traffic_.messages += std::count_if(ghostCount_.begin(), ghostCount_.end(), [](int n) { return n > 0; });
        traffic_.seconds += std::chrono::duration<double>(Clock::now() - start).count();
        ++traffic_.exchanges;
    }

    // Sends out's parts (sendBytes each, process by process) and receives into `in` what arrives (recvBytes from
    // each), as messages between the pairs of processes that have something to say only.
    static void transfer(const std::vector<char>& out, const std::vector<int>& sendBytes,
                         const std::vector<int>& recvBytes, int tag, std::vector<char>& in) {
        const std::vector<int> sendDispl = displacements(sendBytes), recvDispl = displacements(recvBytes);
        in.resize(static_cast<std::size_t>(recvDispl.back()));
        std::vector<MPI_Request> requests;
        for (std::size_t r = 0; r < recvBytes.size(); ++r)
            if (recvBytes[r] > 0)
                MPI_Irecv(in.data() + recvDispl[r], recvBytes[r], MPI_BYTE, static_cast<int>(r), tag, MPI_COMM_WORLD,
                          &requests.emplace_back());
        for (std::size_t r = 0; r < sendBytes.size(); ++r)
            if (sendBytes[r] > 0)
                MPI_Isend(out.data() + sendDispl[r], sendBytes[r], MPI_BYTE, static_cast<int>(r), tag, MPI_COMM_WORLD,
                          &requests.emplace_back());
        MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    }

    // RCB over the particles held, each process's part holding its share of the weight: a fluid particle weighs
    // its load (1 without one), a wall particle nothing.
    void partition(Particles<D>& P, const std::vector<float>& load, const std::vector<double>& shares) {
        held_ = &P;
        load_ = &load;
        int part = world_.rank(), weight = 0;
        float size = static_cast<float>(shares[static_cast<std::size_t>(part)]);
        Zoltan_LB_Set_Part_Sizes(zz_, 1, -1, nullptr, nullptr, nullptr);   // the sizes set before are dropped
        Zoltan_LB_Set_Part_Sizes(zz_, 1, 1, &part, &weight, &size);
        int changes = 0, gids = 0, lids = 0, imports = 0, exports = 0;
        ZOLTAN_ID_PTR importGlobal = nullptr, importLocal = nullptr, exportGlobal = nullptr, exportLocal = nullptr;
        int *importProcs = nullptr, *importParts = nullptr, *exportProcs = nullptr, *exportParts = nullptr;
        const int status = Zoltan_LB_Partition(zz_, &changes, &gids, &lids, &imports, &importGlobal, &importLocal,
                                               &importProcs, &importParts, &exports, &exportGlobal, &exportLocal,
                                               &exportProcs, &exportParts);
        if (status != ZOLTAN_OK) throw std::runtime_error(fmt::format("Zoltan_LB_Partition failed ({})", status));
        std::vector<int> destination(P.size(), world_.rank());
        for (int e = 0; e < exports; ++e) destination[exportLocal[e]] = exportProcs[e];
        Zoltan_LB_Free_Part(&importGlobal, &importLocal, &importProcs, &importParts);
        Zoltan_LB_Free_Part(&exportGlobal, &exportLocal, &exportProcs, &exportParts);
        held_ = nullptr;
        load_ = nullptr;
        ++partitions_;
        int dims = 0;
        std::array<double, 3> lo{}, hi{};
        Zoltan_RCB_Box(zz_, world_.rank(), &dims, &lo[0], &lo[1], &lo[2], &hi[0], &hi[1], &hi[2]);
        for (int k = 0; k < D; ++k) regionLo_[k] = lo[k], regionHi_[k] = hi[k];
        send(P, destination);
    }

    // The imbalance of the present partition, and the share of the load each process should hold. The speed is a
    // running measure over about the last ten advection steps, so that one slow step does not repartition.
    std::vector<double> measureImbalance(const Particles<D>& P, const Workload& work) {
        double mine = static_cast<double>(P.nFluid);
        if (!work.load.empty()) mine = std::accumulate(work.load.begin(), work.load.end(), 0.0);
        constexpr double memory = 0.9;
        walked_ = memory * walked_ + mine * work.steps;
        walkSeconds_ = memory * walkSeconds_ + work.seconds;
        const std::vector<double> both = world_.gatherAll({mine, walkSeconds_ > 0 ? walked_ / walkSeconds_ : 0.0});
        std::vector<double> load, speed;
        for (std::size_t r = 0; r < both.size(); r += 2) load.push_back(both[r]), speed.push_back(both[r + 1]);
        imbalance_ = partitionImbalance(balance_, load, speed);
        return loadShares(balance_, speed);
    }

    // Whether the box of half-width `reach` around x lies inside this process's region, and on a periodic axis
    // inside the grid: then no other process owns x or takes it as a ghost. Points on the faces are left to Zoltan.
    bool inside(const Vec<D>& x, double reach) const {
        for (int k = 0; k < D; ++k) {
            if (!(x[k] - reach > regionLo_[k] && x[k] + reach < regionHi_[k])) return false;
            if (grid_.periodic[k] && !(x[k] - reach > grid_.lo[k] && x[k] + reach < grid_.hi[k])) return false;
        }
        return true;
    }

    int owner(const Vec<D>& x) const {
        std::array<double, 3> c{0, 0, 0};
        for (int k = 0; k < D; ++k) c[k] = x[k];
        int proc = 0, part = 0;
        Zoltan_LB_Point_PP_Assign(zz_, c.data(), &proc, &part);
        return proc;
    }

    // Calls f(lo, hi) for the box of half-width `reach` around x and, on periodic axes, its images across the grid.
    template <class F> void forEachImage(const Vec<D>& x, double reach, F&& f) const {
        std::array<std::array<double, 3>, D> shifts;
        std::array<int, D> n;
        for (int k = 0; k < D; ++k) {
            n[k] = 1;
            shifts[k][0] = 0;
            if (!grid_.periodic[k]) continue;
            const double L = grid_.hi[k] - grid_.lo[k];
            if (x[k] - reach < grid_.lo[k]) shifts[k][n[k]++] = L;
            if (x[k] + reach > grid_.hi[k]) shifts[k][n[k]++] = -L;
        }
        int images = 1;
        for (int k = 0; k < D; ++k) images *= n[k];
        for (int m = 0; m < images; ++m) {
            Vec<D> lo, hi;
            int code = m;
            for (int k = 0; k < D; ++k) {
                const double s = shifts[k][code % n[k]];
                code /= n[k];
                lo[k] = x[k] + s - reach;
                hi[k] = x[k] + s + reach;
            }
            f(lo, hi);
        }
    }

    static int numObjects(void* data, int* error) {
        *error = ZOLTAN_OK;
        return static_cast<int>(static_cast<ZoltanDecomposition*>(data)->held_->size());
    }
    static void objectList(void* data, int, int, ZOLTAN_ID_PTR global, ZOLTAN_ID_PTR local, int, float* weight, int* error) {
        const auto& self = *static_cast<ZoltanDecomposition*>(data);
        const auto& P = *self.held_;
        const auto& load = *self.load_;
        for (std::size_t i = 0; i < P.size(); ++i) {
            global[i] = static_cast<ZOLTAN_ID_TYPE>(P.id[i]);
            local[i] = static_cast<ZOLTAN_ID_TYPE>(i);
            weight[i] = P.kind[i] != Kind::fluid ? 0.0f : load.empty() ? 1.0f : load[i];
        }
        *error = ZOLTAN_OK;
    }
    static int numGeometry(void*, int* error) {
        *error = ZOLTAN_OK;
        return D;
    }
    static void geometry(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR local, int, double* x, int* error) {
        const auto& P = *static_cast<ZoltanDecomposition*>(data)->held_;
        for (int m = 0; m < count; ++m)
            for (int k = 0; k < D; ++k) x[D * m + k] = P.pos[local[m]][k];
        *error = ZOLTAN_OK;
    }

    const Communicator& world_;
    Box<D> grid_;
    Balance balance_;
    double tolerance_;
    Zoltan_Struct* zz_ = nullptr;
    Particles<D>* held_ = nullptr;   // what the callbacks read, during a partition
    const std::vector<float>* load_ = nullptr;
    Vec<D> regionLo_ = Vec<D>::Constant(-std::numeric_limits<double>::infinity());
    Vec<D> regionHi_ = Vec<D>::Constant(std::numeric_limits<double>::infinity());
    std::vector<std::uint32_t> ghostIndex_;   // the particles this process sends as ghosts, destination by destination
    std::vector<int> ghostCount_;             // per destination
    std::vector<int> ghostSources_;           // ghosts received per source, stored in that order
    std::vector<char> ghostsOut_, ghostsIn_;  // the exchanges' messages, kept so that a sub-step allocates nothing
    long partitions_ = 0;
    double imbalance_ = 0;
    double walked_ = 0, walkSeconds_ = 0;   // the rows' load over the steps and the seconds of work, running sums
    Traffic traffic_;
};

} // namespace

template <int D>
std::unique_ptr<Decomposition<D>> makeDecomposition(const Communicator& world, const Box<D>& grid,
                                                    const DecomposeParDict& options) {
    return std::make_unique<ZoltanDecomposition<D>>(world, grid, options);
}

template std::unique_ptr<Decomposition<2>> makeDecomposition<2>(const Communicator&, const Box<2>&,
                                                                const DecomposeParDict&);
template std::unique_ptr<Decomposition<3>> makeDecomposition<3>(const Communicator&, const Box<3>&,
                                                                const DecomposeParDict&);

} // namespace sluice
