// sampleGrid: the fluid interpolated onto the nodes of a structured grid, one VTK image (.vti) per sample and a
// .pvd series, so that ParaView can draw the free surface as the 0.5 iso-surface (contour) of the fluid fraction
// and slice or integrate fields as on a mesh. At each node x:
//   fluidFraction  phi(x) = sum_j V_j W(|x - x_j|)         (1 in the bulk, 0 away from fluid: its mean over a
//                                                          lattice cell is the kernel's integral, 1, with a lattice
//                                                          ripple, 1.0105 at particles and 0.993 at cell centres
//                                                          for Wendland C2 at h = 1.3 dx in 2-D; the fluid only, so
//                                                          phi falls to about 0.5 at a wall's surface)
//   pressure, velocity, density: Shepard averages sum_j f_j V_j W / sum_j V_j W (exact for constant fields; NaN
//                                                          where no fluid is within 2h)
// over the fluid particles within the kernel support. `cells: [nx, ny]` cells between `min` and `max` give
// (nx + 1) (ny + 1) nodes; `spacing: s` gives round(L / s) cells per axis, at least one.
//   grid: { type: sampleGrid, min: [0, 0], max: [2, 1], spacing: 0.01, interval: 0.1 }
#include "core/ParallelLoops.hpp"
#include "functions/FunctionObject.hpp"
#include "io/TimeDirectory.hpp"

#include <fmt/format.h>

#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>

#include <cmath>
#include <limits>

namespace sluice {

namespace {

// Keeps VTK from printing its several-line messages: a failed write reaches the user as one line of ours.
class QuietErrors : public vtkCommand {
public:
    static QuietErrors* New() { return new QuietErrors; }
    void Execute(vtkObject*, unsigned long, void*) override {}
};

} // namespace

template <int D> class SampleGrid : public FunctionObject<D> {
public:
    SampleGrid(const Dict& entry, const FunctionContext& context) : FunctionObject<D>(entry, context) {
        entry.allowOnly({"type", "min", "max", "cells", "spacing", "interval"});
        const auto lo = entry.numbers("min", D), hi = entry.numbers("max", D);
        for (int k = 0; k < D; ++k) {
            min_[k] = lo[static_cast<std::size_t>(k)];
            max_[k] = hi[static_cast<std::size_t>(k)];
            if (!(max_[k] > min_[k])) entry.fail("max", fmt::format("must exceed min on every axis (axis {})", "xyz"[k]));
        }
        if (entry.has("cells") == entry.has("spacing")) entry.failHere("give one of 'cells' and 'spacing'");
        if (entry.has("cells")) {
            const auto n = entry.numbers("cells", D);
            for (int k = 0; k < D; ++k) {
                const double c = n[static_cast<std::size_t>(k)];
                if (!(c >= 1) || c != std::floor(c) || c > 1e6)
                    entry.fail("cells", fmt::format("expected whole numbers of cells from 1 to 1e6, got {}", c));
                cells_[k] = static_cast<long>(c);
            }
        } else {
            const double ds = entry.positive("spacing");
            for (int k = 0; k < D; ++k) {
                const double c = std::max(1.0, std::round((max_[k] - min_[k]) / ds));
                if (c > 1e6) entry.fail("spacing", fmt::format("gives {} cells along {}; at most 1e6", c, "xyz"[k]));
                cells_[k] = static_cast<long>(c);
            }
        }
        double nodes = 1;
        for (int k = 0; k < D; ++k) nodes *= static_cast<double>(cells_[k] + 1);
        if (nodes > 2e8)
            entry.fail(entry.has("cells") ? "cells" : "spacing",
                       fmt::format("gives {:.3g} grid nodes; at most 2e8", nodes));
    }

private:
    void sample(const Snapshot<D>& s) override {
        Vec<D> step;
        std::string size;
        for (int k = 0; k < D; ++k) {
            step[k] = (max_[k] - min_[k]) / static_cast<double>(cells_[k]);
            size += fmt::format("{}{}", k ? " x " : "", cells_[k]);
        }
        auto& out = this->csv(
            "sampleGrid.csv",
            fmt::format("# sampleGrid '{}': the fluid on the nodes of {} cells from {} to {} (spacing {}), one .vti per "
                        "row, series {}.pvd: fluidFraction sum_j V_j W over the fluid, Shepard averages of pressure (Pa), velocity (m/s) and density (kg/m3) "
                        "within 2h (NaN without fluid); fluidVolume is the trapezoidal integral of fluidFraction over "
                        "the grid (m{}); {}\n",
                        this->name(), size, pointText<D>(min_), pointText<D>(max_), pointText<D>(step), this->name(),
                        D == 2 ? "2 per m of depth" : "3", this->sampling()),
            "time,file,fluidVolume");
        const auto image = sampledImage(s, step);
        const std::string file = fmt::format("{}_{:.9g}.vti", this->name(), s.time());
        const auto dir = this->outputDirectory();
        write(image, dir / file);
        series_.push_back({s.time(), file});
        writeCollection(dir / (this->name() + ".pvd"), series_);
        out.row(fmt::format("{:.9g},{},{:.9g}", s.time(), file, fluidVolume(image, step)));
    }

    std::array<long, 3> nodes() const {
        std::array<long, 3> n{1, 1, 1};
        for (int k = 0; k < D; ++k) n[k] = cells_[k] + 1;
        return n;
    }

    // The grid's nodes with the kernel sums of the snapshot at each.
    vtkSmartPointer<vtkImageData> sampledImage(const Snapshot<D>& s, const Vec<D>& step) const {
        const auto n = nodes();
        const std::size_t count = static_cast<std::size_t>(n[0] * n[1] * n[2]);
        vtkNew<vtkDoubleArray> fraction, pressure, velocity, density;
        fraction->SetName("fluidFraction");
        pressure->SetName("pressure");
        density->SetName("density");
        velocity->SetName("velocity");
        velocity->SetNumberOfComponents(3);
        for (vtkDoubleArray* a : {fraction.Get(), pressure.Get(), density.Get(), velocity.Get()})
            a->SetNumberOfTuples(static_cast<vtkIdType>(count));
        double* phi = fraction->GetPointer(0);
        double* p = pressure->GetPointer(0);
        double* rho = density->GetPointer(0);
        double* U = velocity->GetPointer(0);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        parallelFor(count, [&](std::size_t m) {
            const auto ijk = nodeIndex(m, n);
            Vec<D> x;
            for (int k = 0; k < D; ++k) x[k] = min_[k] + static_cast<double>(ijk[k]) * step[k];
            const auto sums = kernelSums(s, x);
            phi[m] = sums.w;
            p[m] = sums.w > 0 ? sums.p / sums.w : nan;
            rho[m] = sums.w > 0 ? sums.rho / sums.w : nan;
            for (int k = 0; k < 3; ++k) U[3 * m + k] = k < D && sums.w > 0 ? sums.U[k] / sums.w : k < D ? nan : 0.0;
        });
        auto image = vtkSmartPointer<vtkImageData>::New();
        image->SetDimensions(static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2]));
        image->SetOrigin(min_[0], min_[1], D == 3 ? min_[D - 1] : 0.0);
        image->SetSpacing(step[0], step[1], D == 3 ? step[D - 1] : 1.0);
        for (vtkDoubleArray* a : {fraction.Get(), pressure.Get(), density.Get(), velocity.Get()})
            image->GetPointData()->AddArray(a);
        return image;
    }

    // VTK's point order: x fastest, then y, then z.
    static std::array<long, 3> nodeIndex(std::size_t m, const std::array<long, 3>& n) {
        return {static_cast<long>(m % n[0]), static_cast<long>((m / n[0]) % n[1]), static_cast<long>(m / (n[0] * n[1]))};
    }

    // The trapezoidal rule over the fluid fraction: a node on the edge of the grid stands for half a cell per axis.
    double fluidVolume(vtkImageData* image, const Vec<D>& step) const {
        const auto n = nodes();
        const double* phi = vtkDoubleArray::SafeDownCast(image->GetPointData()->GetArray("fluidFraction"))->GetPointer(0);
        double volume = 0;
        for (std::size_t m = 0, count = static_cast<std::size_t>(n[0] * n[1] * n[2]); m < count; ++m) {
            const auto ijk = nodeIndex(m, n);
            double weight = 1;
            for (int k = 0; k < D; ++k) weight *= (ijk[k] == 0 || ijk[k] == n[k] - 1 ? 0.5 : 1.0) * step[k];
            volume += weight * phi[m];
        }
        return volume;
    }

    // To a temporary name, then renamed: ParaView never sees half an image.
    static void write(vtkImageData* image, const std::filesystem::path& file) {
        auto tmp = file;
        tmp += ".tmp";
        vtkNew<vtkXMLImageDataWriter> writer;
        vtkNew<QuietErrors> quiet;
        writer->AddObserver(vtkCommand::ErrorEvent, quiet);
        writer->AddObserver(vtkCommand::WarningEvent, quiet);
        writer->SetFileName(tmp.c_str());
        writer->SetInputData(image);
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff();
        writer->SetHeaderTypeToUInt64();
        if (!writer->Write() || writer->GetErrorCode() != 0) {
            std::error_code ignored;
            std::filesystem::remove(tmp, ignored);
            throw std::runtime_error(fmt::format("{}: cannot write the file", file.string()));
        }
        moveIntoPlace(tmp, file);
    }

    Vec<D> min_, max_;
    std::array<long, D> cells_{};
    std::vector<std::pair<double, std::string>> series_;
};

namespace {
const RegisterFunction<SampleGrid> registered{
    "sampleGrid", "fluid fraction, p, U and rho on a structured grid (.vti + .pvd), for iso-surfaces", true};
}

} // namespace sluice
