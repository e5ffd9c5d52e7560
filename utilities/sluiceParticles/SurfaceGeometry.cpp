#include "SurfaceGeometry.hpp"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkCutter.h>
#include <vtkFeatureEdges.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkLine.h>
#include <vtkPlane.h>
#include <vtkPolyData.h>
#include <vtkPolygon.h>
#include <vtkReverseSense.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace sluice {

namespace fs = std::filesystem;

namespace {

// VTK reports a bad file through an error event; keep the message for a one-line error instead of letting VTK
// print to the terminal.
class ErrorCatcher : public vtkCommand {
public:
    static ErrorCatcher* New() { return new ErrorCatcher; }
    void Execute(vtkObject*, unsigned long, void* callData) override {
        if (message.empty() && callData) message = static_cast<const char*>(callData);
    }
    std::string message;
};

// VTK puts the message on the last line, after the file and line of its source.
std::string lastLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    const auto cut = text.rfind('\n');
    return cut == std::string::npos ? text : text.substr(cut + 1);
}

// vtkSTLReader tells ASCII from binary by looking at the bytes, and trusts a binary header's triangle count; a
// truncated binary file or a header claiming billions of triangles is caught here, before VTK reads it.
void checkStlFile(const fs::path& file) {
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot read the STL file ({})", ec.message()));
    if (size == 0) throw std::runtime_error("the STL file is empty");
    std::ifstream in(file, std::ios::binary);
    char header[84] = {};
    in.read(header, sizeof header);
    if (!in && in.gcount() == 0) throw std::runtime_error("cannot read the STL file");
    std::string start(header, static_cast<std::size_t>(in.gcount()));
    const auto text = start.find_first_not_of(" \t\r\n");
    const bool saysSolid = text != std::string::npos && start.compare(text, 5, "solid") == 0;
    std::uint32_t count = 0;
    if (size >= 84) std::memcpy(&count, header + 80, 4);
    const std::uintmax_t binarySize = 84 + 50 * std::uintmax_t(count);
    if (size >= 84 && binarySize == size) return;      // a binary STL, whatever its header's text says
    if (saysSolid) return;                              // ASCII; VTK parses it, and closedness checks the rest
    if (size < 84)
        throw std::runtime_error(fmt::format("not an STL file ({} bytes: too short for a binary STL, and no "
                                             "'solid' line of an ASCII one)", size));
    throw std::runtime_error(fmt::format("not an STL file: no 'solid' line of an ASCII STL, and as a binary STL "
                                         "its header announces {} triangles ({} bytes) but the file has {} bytes",
                                         count, binarySize, size));
}

vtkSmartPointer<vtkPolyData> readStl(const fs::path& file) {
    checkStlFile(file);
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    auto errors = vtkSmartPointer<ErrorCatcher>::New();
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->AddObserver(vtkCommand::WarningEvent, errors);
    reader->SetFileName(file.c_str());
    // The pipeline adds its own report of the reader's failure; the error above says it in one line.
    const bool display = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();
    reader->Update();
    vtkObject::SetGlobalWarningDisplay(display);
    if (!errors->message.empty())
        throw std::runtime_error(fmt::format("cannot read the STL file: {}", lastLine(errors->message)));
    vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
    if (poly->GetNumberOfPolys() == 0)
        throw std::runtime_error("the STL file holds no triangle");
    return poly;
}

vtkSmartPointer<vtkPolyData> place(vtkPolyData* poly, const Placement& p) {
    auto transform = vtkSmartPointer<vtkTransform>::New();
    transform->PostMultiply();
    transform->Scale(p.scale.data());
    if (p.angle != 0) transform->RotateWXYZ(p.angle, p.axis.data());
    transform->Translate(p.translate.data());
    auto filter = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
    filter->SetInputData(poly);
    filter->SetTransform(transform);
    // STL stores every triangle's corners apart: merge them, so that shared edges are shared.
    auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
    triangles->SetInputConnection(filter->GetOutputPort());
    auto clean = vtkSmartPointer<vtkCleanPolyData>::New();
    clean->SetInputConnection(triangles->GetOutputPort());
    clean->SetTolerance(1e-9);
    clean->ConvertPolysToLinesOff();
    clean->ConvertLinesToPointsOff();
    clean->Update();
    return clean->GetOutput();
}

void checkClosed(vtkPolyData* poly) {
    auto edges = vtkSmartPointer<vtkFeatureEdges>::New();
    edges->SetInputData(poly);
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOn();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    vtkPolyData* open = edges->GetOutput();
    if (open->GetNumberOfLines() == 0) return;
    double x[3];
    open->GetPoint(0, x);
    throw std::runtime_error(fmt::format("the surface is not closed: {} open or non-manifold edge(s), one near "
                                         "[{:.6g}, {:.6g}, {:.6g}]; particles need a closed surface to tell inside "
                                         "from outside", open->GetNumberOfLines(), x[0], x[1], x[2]));
}

double signedVolume(vtkPolyData* poly) {
    double volume = 0;
    vtkCellArray* polys = poly->GetPolys();
    vtkIdType n;
    const vtkIdType* ids;
    double a[3], b[3], c[3];
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
        if (n != 3) continue;
        poly->GetPoint(ids[0], a);
        poly->GetPoint(ids[1], b);
        poly->GetPoint(ids[2], c);
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                   a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0;
    }
    return volume;
}

} // namespace

// One vtkImplicitPolyDataDistance per thread: its cell locator keeps search state and is not thread-safe. Each
// also reads its own copy of the surface: vtkDataSet::GetCell(id) returns a cell object the data set keeps, and
// is not thread-safe. Evaluators sharing one surface gave a wrong distance now and then: 2-3 % of the fills of the
// STL wall-layer test lost or gained a particle (300 of 300 right with the copies). Building one reads the shared
// surface, so building is serialised.
struct StlSurface::Evaluators {
    vtkSmartPointer<vtkPolyData> surface;
    std::mutex building;
    tbb::enumerable_thread_specific<vtkSmartPointer<vtkImplicitPolyDataDistance>> perThread{[this] {
        std::lock_guard lock(building);
        auto own = vtkSmartPointer<vtkPolyData>::New();
        own->DeepCopy(surface);
        auto d = vtkSmartPointer<vtkImplicitPolyDataDistance>::New();
        d->SetInput(own);
        return d;
    }};
};

StlSurface::StlSurface(const fs::path& file, const Placement& placement) : evaluators_(new Evaluators) {
    vtkSmartPointer<vtkPolyData> poly = place(readStl(file), placement);
    checkClosed(poly);
    volume_ = signedVolume(poly);
    double bounds[6];
    poly->GetBounds(bounds);
    const double extent = std::max({bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]});
    if (!(std::abs(volume_) > 1e-12 * extent * extent * extent))
        throw std::runtime_error("the closed surface encloses no volume");
    if (volume_ < 0) {   // triangles wound inward: turn them, so that the distance is negative inside
        auto reverse = vtkSmartPointer<vtkReverseSense>::New();
        reverse->SetInputData(poly);
        reverse->ReverseCellsOn();
        reverse->Update();
        poly = reverse->GetOutput();
        volume_ = -volume_;
    }
    for (int k = 0; k < 3; ++k) lo_[k] = bounds[2 * k], hi_[k] = bounds[2 * k + 1];
    triangles_ = static_cast<std::size_t>(poly->GetNumberOfPolys());
    evaluators_->surface = poly;
}

StlSurface::~StlSurface() = default;
StlSurface::StlSurface(StlSurface&&) noexcept = default;

double StlSurface::signedDistance(const Vec<3>& x) const {
    double point[3] = {x[0], x[1], x[2]};
    return evaluators_->perThread.local()->EvaluateFunction(point);
}

std::vector<std::array<Vec<3>, 2>> StlSurface::section(int axis, double at) const {
    auto plane = vtkSmartPointer<vtkPlane>::New();
    double origin[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
    origin[axis] = at;
    normal[axis] = 1;
    plane->SetOrigin(origin);
    plane->SetNormal(normal);
    auto cutter = vtkSmartPointer<vtkCutter>::New();
    cutter->SetInputData(evaluators_->surface);
    cutter->SetCutFunction(plane);
    cutter->Update();
    vtkPolyData* lines = cutter->GetOutput();
    std::vector<std::array<Vec<3>, 2>> segments;
    vtkCellArray* cells = lines->GetLines();
    vtkIdType n;
    const vtkIdType* ids;
    for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
        for (vtkIdType k = 0; k + 1 < n; ++k) {
            std::array<Vec<3>, 2> s;
            lines->GetPoint(ids[k], s[0].data());
            lines->GetPoint(ids[k + 1], s[1].data());
            segments.push_back(s);
        }
    return segments;
}

StlSection::StlSection(std::shared_ptr<const StlSurface> surface, int axis, double at) :
    surface_(std::move(surface)), axis_(axis), at_(at), segments_(surface_->section(axis, at)) {
    if (segments_.empty()) throw std::invalid_argument(fmt::format("the plane {} = {} does not cut the surface", "xyz"[axis], at));
    const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
    lo_.setConstant(std::numeric_limits<double>::infinity());
    hi_.setConstant(-std::numeric_limits<double>::infinity());
    for (const auto& s : segments_)
        for (const auto& x : s) {
            lo_ = lo_.cwiseMin(Vec<2>(x[u], x[v]));
            hi_ = hi_.cwiseMax(Vec<2>(x[u], x[v]));
        }
}

Vec<3> StlSection::embed(const Vec<2>& x) const {
    Vec<3> p;
    p[axis_] = at_;
    p[axis_ == 0 ? 1 : 0] = x[0];
    p[axis_ == 2 ? 1 : 2] = x[1];
    return p;
}

double StlSection::signedDistance(const Vec<2>& x) const {
    const Vec<3> p = embed(x);
    double nearest2 = std::numeric_limits<double>::infinity();
    for (const auto& s : segments_) {
        double t, closest[3];
        nearest2 = std::min(nearest2, vtkLine::DistanceToLine(p.data(), s[0].data(), s[1].data(), t, closest));
    }
    return std::copysign(std::sqrt(nearest2), surface_->signedDistance(p));
}

PolygonSet::PolygonSet(std::vector<std::vector<Vec<2>>> loops) {
    if (loops.empty()) throw std::invalid_argument("no closed loop");
    lo_.setConstant(std::numeric_limits<double>::infinity());
    hi_.setConstant(-std::numeric_limits<double>::infinity());
    for (const auto& loop : loops) {
        if (loop.size() < 3) throw std::invalid_argument(fmt::format("a loop of {} point(s); a polygon needs 3", loop.size()));
        double area = 0;
        std::vector<std::array<double, 3>> points;
        std::array<double, 6> bounds{1e300, -1e300, 1e300, -1e300, 0, 0};
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const Vec<2>& a = loop[k];
            const Vec<2>& b = loop[(k + 1) % loop.size()];
            area += 0.5 * (a[0] * b[1] - a[1] * b[0]);
            points.push_back({a[0], a[1], 0});
            bounds[0] = std::min(bounds[0], a[0]), bounds[1] = std::max(bounds[1], a[0]);
            bounds[2] = std::min(bounds[2], a[1]), bounds[3] = std::max(bounds[3], a[1]);
            lo_ = lo_.cwiseMin(a);
            hi_ = hi_.cwiseMax(a);
        }
        if (std::abs(area) <= 1e-12 * (hi_ - lo_).squaredNorm()) throw std::invalid_argument("a loop encloses no area");
        loops_.push_back(std::move(points));
        bounds_.push_back(bounds);
    }
}

double PolygonSet::signedDistance(const Vec<2>& x) const {
    double point[3] = {x[0], x[1], 0}, normal[3] = {0, 0, 1};
    double nearest2 = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (std::size_t l = 0; l < loops_.size(); ++l) {
        const auto& loop = loops_[l];
        for (std::size_t k = 0; k < loop.size(); ++k) {
            double t, closest[3];   // the finite segment (the three-argument form measures to the infinite line)
            nearest2 = std::min(nearest2, vtkLine::DistanceToLine(point, loop[k].data(), loop[(k + 1) % loop.size()].data(), t, closest));
        }
        auto bounds = bounds_[l];
        if (vtkPolygon::PointInPolygon(point, static_cast<int>(loop.size()), const_cast<double*>(loop[0].data()),
                                       bounds.data(), normal) == 1)
            inside = !inside;
    }
    return inside ? -std::sqrt(nearest2) : std::sqrt(nearest2);
}

} // namespace sluice
