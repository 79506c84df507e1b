#include "render/ShapeSceneImpl.h"

#include "render/SceneColors.h"

#include "raster/ViewPreset.h"
#include "shape/Shape.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkGlyph3D.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkLightKit.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace zm::render {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("zm::render::ShapeScene", text); }

vtkSmartPointer<vtkPolyData> surfaceOf(const TriangleMesh& mesh) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(mesh.vertexCount());
    for (int i = 0; i < mesh.vertexCount(); ++i) {
        const Vec3& p = mesh.vertices[static_cast<std::size_t>(i)];
        points->SetPoint(i, p.x(), p.y(), p.z());
    }
    vtkNew<vtkCellArray> polys;
    polys->AllocateExact(mesh.faceCount(), 3 * mesh.faceCount());
    for (const Tri& t : mesh.faces) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> raw;
    raw->SetPoints(points);
    raw->SetPolys(polys);
    // The original vertex of every point, kept through the normals filter's splitting.
    vtkNew<vtkIntArray> vertexIds;
    vertexIds->SetName("zm-vertex");
    vertexIds->SetNumberOfTuples(mesh.vertexCount());
    for (int i = 0; i < mesh.vertexCount(); ++i) vertexIds->SetValue(i, i);
    raw->GetPointData()->AddArray(vertexIds);

    // Smooth shading with sharp creases kept; splitting duplicates points but keeps the
    // cells (and their order), so cell i is still face i.
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(raw);
    normals->SetFeatureAngle(40.0);
    normals->SplittingOn();
    normals->ConsistencyOff();
    normals->AutoOrientNormalsOff();
    normals->ComputeCellNormalsOff();
    normals->Update();
    vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(normals->GetOutput());
    if (out->GetNumberOfCells() != mesh.faceCount()) out->ShallowCopy(raw);  // never expected
    return out;
}

void setCellColors(vtkPolyData* poly, const std::vector<Rgba>& colors) {
    vtkNew<vtkUnsignedCharArray> array;
    array->SetName("colors");
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(colors.size()));
    for (std::size_t i = 0; i < colors.size(); ++i) {
        unsigned char* t = array->GetPointer(static_cast<vtkIdType>(3 * i));
        t[0] = colors[i].r, t[1] = colors[i].g, t[2] = colors[i].b;
    }
    poly->GetCellData()->SetScalars(array);
    poly->Modified();
}

double diagonal(const Eigen::AlignedBox3d& b) { return b.isEmpty() ? 0.0 : b.diagonal().norm(); }

}  // namespace

ShapeScene::ShapeScene() : impl_(std::make_unique<Impl>()) {
    Impl& d = *impl_;
    d.renderer->SetLayer(0);
    d.renderer->GradientBackgroundOn();
    d.renderer->SetBackground(0.93, 0.94, 0.96);
    d.renderer->SetBackground2(0.72, 0.76, 0.82);
    d.renderer->SetBackgroundAlpha(1.0);  // opaque: Qt composites the widget's alpha
    d.renderer->RemoveAllLights();
    vtkNew<vtkLightKit> lights;
    lights->AddLightsToRenderer(d.renderer);
    d.overlay->SetLayer(1);
    d.overlay->InteractiveOff();
    d.overlay->SetActiveCamera(d.renderer->GetActiveCamera());
    d.overlay->LightFollowCameraOn();
    d.legend->GetTextProperty()->SetFontSize(14);
    d.legend->GetTextProperty()->SetColor(0.15, 0.15, 0.2);
    d.legend->SetPosition(10, 10);
    d.renderer->AddActor2D(d.legend);
    d.legend->SetVisibility(false);
    d.updateLegend();
    resetCamera();
}

ShapeScene::~ShapeScene() = default;

void ShapeScene::setChangedCallback(std::function<void()> callback) { impl_->changed = std::move(callback); }

void ShapeScene::setShape(int slot, const Shape* shape) {
    if (slot < 0 || slot >= SlotCount) return;
    Impl& d = *impl_;
    SlotActors& s = d.entries[static_cast<std::size_t>(slot)];
    const bool wasEmpty = empty();
    if (s.surfaceActor) d.renderer->RemoveActor(s.surfaceActor);
    if (s.jointsActor) d.overlay->RemoveActor(s.jointsActor);
    if (s.bonesActor) d.overlay->RemoveActor(s.bonesActor);
    s = SlotActors{};
    if (shape && !shape->mesh.empty()) {
        s.present = true;
        s.shape = *shape;
        s.bounds = shape->mesh.bounds();
        s.up = shape->annotations.up;
        s.surface = surfaceOf(shape->mesh);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(s.surface);
        mapper->SetScalarModeToUseCellData();
        mapper->SetColorModeToDirectScalars();
        mapper->ScalarVisibilityOn();
        s.surfaceActor = vtkSmartPointer<vtkActor>::New();
        s.surfaceActor->SetMapper(mapper);
        s.surfaceActor->GetProperty()->SetSpecular(0.15);
        s.surfaceActor->GetProperty()->SetSpecularPower(20);
        d.renderer->AddActor(s.surfaceActor);
        d.recolor(slot);

        if (shape->annotations.lbs && !shape->annotations.lbs->skeleton.empty()) {
            const Skeleton& sk = shape->annotations.lbs->skeleton;
            const double r = 0.012 * diagonal(s.bounds);
            vtkNew<vtkPoints> joints;
            for (const Vec3& j : sk.joints) joints->InsertNextPoint(j.x(), j.y(), j.z());
            vtkNew<vtkPolyData> jointCloud;
            jointCloud->SetPoints(joints);
            vtkNew<vtkSphereSource> sphere;
            sphere->SetRadius(r);
            sphere->SetThetaResolution(14);
            sphere->SetPhiResolution(10);
            vtkNew<vtkGlyph3D> glyphs;
            glyphs->SetInputData(jointCloud);
            glyphs->SetSourceConnection(sphere->GetOutputPort());
            glyphs->ScalingOff();
            vtkNew<vtkPolyDataMapper> jm;
            jm->SetInputConnection(glyphs->GetOutputPort());
            s.jointsActor = vtkSmartPointer<vtkActor>::New();
            s.jointsActor->SetMapper(jm);
            s.jointsActor->GetProperty()->SetColor(0.98, 0.80, 0.15);
            s.jointsActor->PickableOff();

            vtkNew<vtkCellArray> lines;
            for (const Bone& b : sk.bones) {
                if (b.parent < 0 || b.child < 0 || b.parent >= sk.jointCount() || b.child >= sk.jointCount()) continue;
                const vtkIdType ids[2] = {b.parent, b.child};
                lines->InsertNextCell(2, ids);
            }
            vtkNew<vtkPolyData> bones;
            bones->SetPoints(joints);
            bones->SetLines(lines);
            vtkNew<vtkPolyDataMapper> bm;
            bm->SetInputData(bones);
            s.bonesActor = vtkSmartPointer<vtkActor>::New();
            s.bonesActor->SetMapper(bm);
            s.bonesActor->GetProperty()->SetColor(0.95, 0.65, 0.05);
            s.bonesActor->GetProperty()->SetLineWidth(3.0);
            s.bonesActor->GetProperty()->LightingOff();
            s.bonesActor->PickableOff();
            d.overlay->AddActor(s.bonesActor);
            d.overlay->AddActor(s.jointsActor);
        }
    }
    d.layout();
    d.updateVisibility();
    d.legend->SetVisibility(!empty());
    if (wasEmpty && !empty()) resetCamera();
    d.notify();
}

void ShapeScene::updateColors(int slot, const Shape& shape) {
    if (slot < 0 || slot >= SlotCount) return;
    Impl& d = *impl_;
    SlotActors& s = d.entries[static_cast<std::size_t>(slot)];
    if (!s.present || shape.mesh.faceCount() != s.shape.mesh.faceCount()) return;
    s.shape.faceSegments = shape.faceSegments;
    s.shape.annotations = shape.annotations;
    s.up = shape.annotations.up;
    d.recolor(slot);
    d.layout();
    d.notify();
}

bool ShapeScene::hasShape(int slot) const {
    return slot >= 0 && slot < SlotCount && impl_->entries[static_cast<std::size_t>(slot)].present;
}

bool ShapeScene::empty() const {
    return std::none_of(impl_->entries.begin(), impl_->entries.end(), [](const SlotActors& s) { return s.present; });
}

void ShapeScene::setColorMode(SceneColorMode mode) {
    Impl& d = *impl_;
    if (d.mode == mode) return;
    d.mode = mode;
    for (int i = 0; i < SlotCount; ++i) d.recolor(i);
    d.updateLegend();
    d.notify();
}

SceneColorMode ShapeScene::colorMode() const { return impl_->mode; }

void ShapeScene::setSkeletonVisible(bool visible) {
    Impl& d = *impl_;
    d.skeletonVisible = visible;
    d.updateVisibility();
    d.notify();
}

void ShapeScene::setPlacement(const TriangleMesh* mesh, const std::vector<std::int8_t>& zones) {
    Impl& d = *impl_;
    if (d.placement) d.renderer->RemoveActor(d.placement);
    d.placement = nullptr;
    if (mesh && !mesh->empty()) {
        vtkSmartPointer<vtkPolyData> poly = surfaceOf(*mesh);
        // Point colours: the normals filter may split points, so each point's zone is
        // looked up through the original vertex id it carries ("zm-vertex").
        vtkNew<vtkUnsignedCharArray> colors;
        colors->SetNumberOfComponents(3);
        colors->SetName("zones");
        const vtkIdType n = poly->GetNumberOfPoints();
        colors->SetNumberOfTuples(n);
        vtkDataArray* ids = poly->GetPointData()->GetArray("zm-vertex");
        for (vtkIdType i = 0; i < n; ++i) {
            const auto v = static_cast<std::size_t>(ids ? ids->GetTuple1(i) : static_cast<double>(i));
            const bool restricted = v < zones.size() && zones[v] < 0;
            const unsigned char intrusion[3] = {190, 30, 170}, sand[3] = {226, 205, 165};
            colors->SetTypedTuple(i, restricted ? intrusion : sand);
        }
        poly->GetPointData()->SetScalars(colors);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        mapper->SetScalarModeToUsePointData();
        mapper->SetColorModeToDirectScalars();
        d.placement = vtkSmartPointer<vtkActor>::New();
        d.placement->SetMapper(mapper);
        d.placement->PickableOff();
        d.renderer->AddActor(d.placement);
    }
    d.updateVisibility();
    d.updateLegend();
    d.notify();
}

bool ShapeScene::hasPlacement() const { return impl_->placement != nullptr; }

void ShapeScene::setPlacementVisible(bool visible) {
    impl_->placementVisible = visible;
    impl_->updateVisibility();
    impl_->updateLegend();
    impl_->notify();
}

bool ShapeScene::placementVisible() const { return impl_->placementVisible; }

void ShapeScene::setResult(const TriangleMesh* merged) {
    Impl& d = *impl_;
    if (d.result) d.renderer->RemoveActor(d.result);
    d.result = nullptr;
    if (merged && !merged->empty()) {
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(surfaceOf(*merged));
        mapper->ScalarVisibilityOff();
        d.result = vtkSmartPointer<vtkActor>::New();
        d.result->SetMapper(mapper);
        const Rgba c = resultColor();
        d.result->GetProperty()->SetColor(c.r / 255.0, c.g / 255.0, c.b / 255.0);
        d.result->GetProperty()->SetSpecular(0.25);
        d.result->GetProperty()->SetSpecularPower(30);
        d.result->PickableOff();
        d.renderer->AddActor(d.result);
    }
    d.legend->SetVisibility(!empty() || d.result);
    d.updateVisibility();
    d.updateLegend();
    d.notify();
}

bool ShapeScene::hasResult() const { return impl_->result != nullptr; }

void ShapeScene::setResultVisible(bool visible) {
    impl_->resultVisible = visible;
    impl_->updateVisibility();
    impl_->updateLegend();
    impl_->notify();
}

bool ShapeScene::resultVisible() const { return impl_->resultVisible; }

void ShapeScene::setGashCurves(const std::vector<std::array<double, 3>>& ends) {
    Impl& d = *impl_;
    if (d.gash) d.overlay->RemoveActor(d.gash);
    d.gash = nullptr;
    d.gashSegments = static_cast<int>(ends.size() / 2);
    if (d.gashSegments > 0) {
        vtkNew<vtkPoints> points;
        points->SetDataTypeToDouble();
        vtkNew<vtkCellArray> lines;
        for (std::size_t i = 0; i + 1 < ends.size(); i += 2) {
            const vtkIdType ids[2] = {points->InsertNextPoint(ends[i].data()), points->InsertNextPoint(ends[i + 1].data())};
            lines->InsertNextCell(2, ids);
        }
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(points);
        poly->SetLines(lines);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        d.gash = vtkSmartPointer<vtkActor>::New();
        d.gash->SetMapper(mapper);
        d.gash->GetProperty()->SetColor(0.9, 0.05, 0.05);
        d.gash->GetProperty()->SetLineWidth(3.0);
        d.gash->GetProperty()->LightingOff();
        d.gash->PickableOff();
        d.overlay->AddActor(d.gash);
    }
    d.updateVisibility();
    d.updateLegend();
    d.notify();
}

bool ShapeScene::hasGashCurves() const { return impl_->gash != nullptr; }
int ShapeScene::gashSegmentCount() const { return impl_->gashSegments; }

void ShapeScene::setGashCurvesVisible(bool visible) {
    impl_->gashVisible = visible;
    impl_->updateVisibility();
    impl_->updateLegend();
    impl_->notify();
}

bool ShapeScene::gashCurvesVisible() const { return impl_->gashVisible; }

bool ShapeScene::gashCurvesShown() const { return impl_->gash && impl_->gash->GetVisibility(); }

bool ShapeScene::skeletonVisible() const { return impl_->skeletonVisible; }

void ShapeScene::setHighlight(int slot, int segment) {
    Impl& d = *impl_;
    for (int i = 0; i < SlotCount; ++i) {
        SlotActors& s = d.entries[static_cast<std::size_t>(i)];
        const int want = i == slot ? segment : -1;
        if (s.highlight == want) continue;
        s.highlight = want;
        d.recolor(i);
    }
    d.notify();
}

void ShapeScene::setBackground(const QColor& top, const QColor& bottom) {
    Impl& d = *impl_;
    if (bottom.isValid()) {
        d.renderer->GradientBackgroundOn();
        d.renderer->SetBackground(bottom.redF(), bottom.greenF(), bottom.blueF());
        d.renderer->SetBackground2(top.redF(), top.greenF(), top.blueF());
    } else {
        d.renderer->GradientBackgroundOff();
        d.renderer->SetBackground(top.redF(), top.greenF(), top.blueF());
    }
    d.notify();
}

void ShapeScene::setStandardView(StandardView view) {
    Impl& d = *impl_;
    ViewPreset preset = ViewPreset::ThreeQuarter;
    switch (view) {
        case StandardView::Front: preset = ViewPreset::Front; break;
        case StandardView::Side: preset = ViewPreset::Side; break;
        case StandardView::Top: preset = ViewPreset::Top; break;
        case StandardView::Iso: preset = ViewPreset::ThreeQuarter; break;
    }
    const ViewDirection dir = presetDirection(preset, d.viewUp());
    vtkCamera* cam = d.renderer->GetActiveCamera();
    cam->SetFocalPoint(0, 0, 0);
    cam->SetPosition(-dir.forward.x(), -dir.forward.y(), -dir.forward.z());
    cam->SetViewUp(dir.up.x(), dir.up.y(), dir.up.z());
    d.renderer->ResetCamera();
    d.renderer->ResetCameraClippingRange();
    d.notify();
}

void ShapeScene::resetCamera() { setStandardView(StandardView::Iso); }

PickResult ShapeScene::pick(double x, double y) const {
    PickResult r;
    const Impl& d = *impl_;
    if (empty()) return r;
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.0005);
    if (!picker->Pick(x, y, 0, d.renderer)) return r;
    vtkActor* actor = picker->GetActor();
    for (int i = 0; i < SlotCount; ++i) {
        const SlotActors& s = d.entries[static_cast<std::size_t>(i)];
        if (s.present && actor == s.surfaceActor.GetPointer()) {
            r.slot = i;
            r.face = static_cast<int>(picker->GetCellId());
            double p[3];
            picker->GetPickPosition(p);
            r.position = {p[0], p[1], p[2]};
            if (r.face >= s.shape.mesh.faceCount()) r.face = -1;
        }
    }
    return r;
}

double ShapeScene::sceneSize() const {
    double b[6];
    impl_->renderer->ComputeVisiblePropBounds(b);
    if (b[0] > b[1]) return 0;
    return std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

std::array<double, 3> ShapeScene::slotOffset(int slot) const {
    if (slot < 0 || slot >= SlotCount) return {0, 0, 0};
    return impl_->entries[static_cast<std::size_t>(slot)].offset;
}

double ShapeScene::slotScale(int slot) const {
    if (slot < 0 || slot >= SlotCount) return 1;
    return impl_->entries[static_cast<std::size_t>(slot)].scale;
}

std::array<double, 3> ShapeScene::toShapeCoordinates(int slot, const std::array<double, 3>& p) const {
    const std::array<double, 3> o = slotOffset(slot);
    const double s = slotScale(slot);
    return {(p[0] - o[0]) / s, (p[1] - o[1]) / s, (p[2] - o[2]) / s};
}

// ---- Impl

void ShapeScene::Impl::recolor(int slot) {
    SlotActors& s = entries[static_cast<std::size_t>(slot)];
    if (!s.present) return;
    setCellColors(s.surface, faceColors(s.shape, mode, s.highlight));
}

UpAxis ShapeScene::Impl::viewUp() const {
    if (entries[BaseSlot].present) return entries[BaseSlot].up;
    if (entries[AnimalSlot].present) return entries[AnimalSlot].up;
    return UpAxis{};
}

void ShapeScene::Impl::layout() {
    // The base stays where it is. The animal is scaled to the base's bounding-box
    // diagonal (the design problem's placement) and stands on the same ground diagonally
    // to the left of and in front of the base (along −side + front: the screen's left in
    // the three-quarter view), far enough that their ground footprints do not overlap.
    SlotActors& base = entries[BaseSlot];
    SlotActors& animal = entries[AnimalSlot];
    base.offset = {0, 0, 0};
    base.scale = 1;
    animal.offset = {0, 0, 0};
    animal.scale = 1;
    if (base.present && animal.present) {
        const UpAxis up = base.up;
        const auto side = static_cast<std::size_t>((up.axis + 2) % 3);
        const auto front = static_cast<std::size_t>((up.axis + 1) % 3);
        const double db = diagonal(base.bounds), da = diagonal(animal.bounds);
        animal.scale = da > 0 && db > 0 ? db / da : 1.0;
        const Eigen::AlignedBox3d a(animal.bounds.min() * animal.scale, animal.bounds.max() * animal.scale);
        auto footprint = [&](const Eigen::AlignedBox3d& b) {
            return 0.5 * std::hypot(b.sizes()[static_cast<int>(side)], b.sizes()[static_cast<int>(front)]);
        };
        const double d = (footprint(base.bounds) + footprint(a)) * 1.1;
        const Vec3 bc = base.bounds.center(), ac = a.center();
        animal.offset[side] = bc[static_cast<int>(side)] - ac[static_cast<int>(side)] - d / std::sqrt(2.0);
        animal.offset[front] = bc[static_cast<int>(front)] - ac[static_cast<int>(front)] + d / std::sqrt(2.0);
        animal.offset[static_cast<std::size_t>(up.axis)] =
            up.sign > 0 ? base.bounds.min()[up.axis] - a.min()[up.axis] : base.bounds.max()[up.axis] - a.max()[up.axis];
    }
    for (SlotActors& s : entries) {
        if (!s.present) continue;
        for (vtkActor* actor : {s.surfaceActor.GetPointer(), s.jointsActor.GetPointer(), s.bonesActor.GetPointer()}) {
            if (!actor) continue;
            actor->SetPosition(s.offset.data());
            actor->SetScale(s.scale);
        }
    }
}

void ShapeScene::Impl::updateVisibility() {
    const bool merged = result && resultVisible;
    if (result) result->SetVisibility(merged);
    if (gash) gash->SetVisibility(merged && gashVisible);
    const bool placed = placement && placementVisible && !merged;
    if (placement) placement->SetVisibility(placed);
    for (int i = 0; i < SlotCount; ++i) {
        SlotActors& s = entries[static_cast<std::size_t>(i)];
        if (!s.present) continue;
        const bool shown = !merged && !(placed && i == AnimalSlot);
        s.surfaceActor->SetVisibility(shown);
        if (s.jointsActor) s.jointsActor->SetVisibility(shown && skeletonVisible);
        if (s.bonesActor) s.bonesActor->SetVisibility(shown && skeletonVisible);
    }
}

void ShapeScene::Impl::updateLegend() {
    QString text;
    switch (mode) {
        case SceneColorMode::Segments: text = tr("Colours: segments"); break;
        case SceneColorMode::VdrLabels:
            text = tr("Colours: VDR labels (red = restricted, green = free; lighter = finite distance)");
            break;
        case SceneColorMode::Salience: text = tr("Colours: salience (orange = salient)"); break;
        case SceneColorMode::Plain: text = tr("Colours: plain"); break;
    }
    if (result && resultVisible)
        text = tr("Design result: the merged object (Ctrl+Shift+R shows the base and the animal)");
    if (result && resultVisible && gash && gashVisible)
        text += QLatin1Char('\n') + tr("Red: gash curves, where the base surface cuts the animal");
    else if (placement && placementVisible)
        text += QLatin1Char('\n') + tr("Evaluated placement: the animal on the base; magenta = inside a restricted zone");
    legend->SetInput(text.toUtf8().constData());
}

}  // namespace zm::render
