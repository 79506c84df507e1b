#include "render/HandleOverlay.h"

#include "render/ShapeSceneImpl.h"

#include <vtkCellArray.h>
#include <vtkGlyph3D.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace zm::render {

namespace {
// Colours of the glyphs: free handles cyan, pinned red, highlighted white-yellow.
constexpr unsigned char kFree[3] = {40, 200, 230}, kPinned[3] = {225, 40, 40}, kHighlight[3] = {255, 245, 140};
}  // namespace

struct HandleOverlay::Impl {
    ShapeScene* scene = nullptr;
    std::vector<Point> positions;
    std::vector<std::pair<int, int>> bones;
    std::vector<bool> pinned;
    int highlight = -1;
    double radius = 0;
    bool visible = true;
    vtkSmartPointer<vtkPoints> points;
    vtkSmartPointer<vtkPolyData> cloud;   // one point per handle, coloured
    vtkSmartPointer<vtkPolyData> lines;   // bones
    vtkSmartPointer<vtkActor> glyphActor, boneActor;

    vtkRenderer* overlay() const { return scene->impl().overlay; }

    void removeActors() {
        if (glyphActor) overlay()->RemoveActor(glyphActor);
        if (boneActor) overlay()->RemoveActor(boneActor);
        glyphActor = boneActor = nullptr;
        points = nullptr;
        cloud = lines = nullptr;
    }

    void recolor() {
        if (!cloud) return;
        auto* colors = vtkUnsignedCharArray::SafeDownCast(cloud->GetPointData()->GetScalars());
        for (int i = 0; i < static_cast<int>(positions.size()); ++i) {
            const unsigned char* c = i == highlight ? kHighlight : (pinned[static_cast<std::size_t>(i)] ? kPinned : kFree);
            colors->SetTypedTuple(i, c);
        }
        colors->Modified();
    }

    void build() {
        removeActors();
        if (positions.empty()) return;
        points = vtkSmartPointer<vtkPoints>::New();
        for (const Point& p : positions) points->InsertNextPoint(p.data());
        cloud = vtkSmartPointer<vtkPolyData>::New();
        cloud->SetPoints(points);
        vtkNew<vtkUnsignedCharArray> colors;
        colors->SetNumberOfComponents(3);
        colors->SetNumberOfTuples(static_cast<vtkIdType>(positions.size()));
        cloud->GetPointData()->SetScalars(colors);
        recolor();
        vtkNew<vtkSphereSource> sphere;
        sphere->SetRadius(radius);
        sphere->SetThetaResolution(16);
        sphere->SetPhiResolution(12);
        vtkNew<vtkGlyph3D> glyphs;
        glyphs->SetInputData(cloud);
        glyphs->SetSourceConnection(sphere->GetOutputPort());
        glyphs->ScalingOff();
        glyphs->SetColorModeToColorByScalar();
        vtkNew<vtkPolyDataMapper> gm;
        gm->SetInputConnection(glyphs->GetOutputPort());
        glyphActor = vtkSmartPointer<vtkActor>::New();
        glyphActor->SetMapper(gm);
        glyphActor->PickableOff();
        vtkNew<vtkCellArray> cells;
        const auto n = static_cast<int>(positions.size());
        for (const auto& [a, b] : bones) {
            if (a < 0 || b < 0 || a >= n || b >= n) continue;
            const vtkIdType ids[2] = {a, b};
            cells->InsertNextCell(2, ids);
        }
        lines = vtkSmartPointer<vtkPolyData>::New();
        lines->SetPoints(points);  // shared: moving a handle moves its bones
        lines->SetLines(cells);
        vtkNew<vtkPolyDataMapper> bm;
        bm->SetInputData(lines);
        boneActor = vtkSmartPointer<vtkActor>::New();
        boneActor->SetMapper(bm);
        boneActor->GetProperty()->SetColor(0.10, 0.55, 0.70);
        boneActor->GetProperty()->SetLineWidth(3.0);
        boneActor->GetProperty()->LightingOff();
        boneActor->PickableOff();
        overlay()->AddActor(boneActor);
        overlay()->AddActor(glyphActor);
        glyphActor->SetVisibility(visible);
        boneActor->SetVisibility(visible);
    }
};

HandleOverlay::HandleOverlay(ShapeScene* scene) : d_(std::make_unique<Impl>()) { d_->scene = scene; }

HandleOverlay::~HandleOverlay() { d_->removeActors(); }

void HandleOverlay::setHandles(std::vector<Point> positions, std::vector<std::pair<int, int>> bones, double radius) {
    Impl& d = *d_;
    d.positions = std::move(positions);
    d.bones = std::move(bones);
    d.radius = radius;
    d.pinned.assign(d.positions.size(), false);
    if (d.highlight >= static_cast<int>(d.positions.size())) d.highlight = -1;
    d.build();
    d.scene->impl().notify();
}

void HandleOverlay::setPinned(const std::vector<int>& handles) {
    Impl& d = *d_;
    d.pinned.assign(d.positions.size(), false);
    for (int h : handles)
        if (h >= 0 && h < count()) d.pinned[static_cast<std::size_t>(h)] = true;
    d.recolor();
    d.scene->impl().notify();
}

void HandleOverlay::moveHandle(int handle, const Point& position) {
    Impl& d = *d_;
    if (handle < 0 || handle >= count()) return;
    d.positions[static_cast<std::size_t>(handle)] = position;
    d.points->SetPoint(handle, position.data());
    d.points->Modified();
    d.cloud->Modified();
    d.lines->Modified();
    d.scene->impl().notify();
}

void HandleOverlay::setHighlight(int handle) {
    Impl& d = *d_;
    if (handle >= count()) handle = -1;
    if (d.highlight == handle) return;
    d.highlight = handle;
    d.recolor();
    d.scene->impl().notify();
}

void HandleOverlay::setVisible(bool visible) {
    Impl& d = *d_;
    d.visible = visible;
    if (d.glyphActor) d.glyphActor->SetVisibility(visible);
    if (d.boneActor) d.boneActor->SetVisibility(visible);
    d.scene->impl().notify();
}

bool HandleOverlay::visible() const { return d_->visible && !d_->positions.empty(); }
int HandleOverlay::count() const { return static_cast<int>(d_->positions.size()); }
const std::vector<std::pair<int, int>>& HandleOverlay::lines() const { return d_->bones; }
HandleOverlay::Point HandleOverlay::position(int handle) const {
    return handle >= 0 && handle < count() ? d_->positions[static_cast<std::size_t>(handle)] : Point{0, 0, 0};
}
bool HandleOverlay::pinned(int handle) const {
    return handle >= 0 && handle < count() && d_->pinned[static_cast<std::size_t>(handle)];
}
int HandleOverlay::highlight() const { return d_->highlight; }
double HandleOverlay::radius() const { return d_->radius; }

}  // namespace zm::render
