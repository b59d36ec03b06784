#include "VtkVolumeView.h"

#include "render/GlContext.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersion.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <stdexcept>
#include <vector>

namespace phasecast::bench {

using namespace fusion;

namespace {

int vtkScalarType(ScalarType t) {
    switch (t) {
        case ScalarType::UInt8: return VTK_UNSIGNED_CHAR;
        case ScalarType::Int8: return VTK_SIGNED_CHAR;
        case ScalarType::UInt16: return VTK_UNSIGNED_SHORT;
        case ScalarType::Int16: return VTK_SHORT;
        case ScalarType::Float32: return VTK_FLOAT;
    }
    throw std::invalid_argument("VTK peer: unknown scalar type");
}

// Frame k as vtkImageData over the sequence's own buffer (VTK only reads it; the sequence
// outlives the view). VTK's origin is the centre of voxel 0, as VolumeGeometry's is.
vtkSmartPointer<vtkImageData> imageOfFrame(const VolumeSequence& s, std::size_t k) {
    const VolumeGeometry& g = s.geometry;
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(g.dims.x, g.dims.y, g.dims.z);
    image->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
    image->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
    double direction[9];
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) direction[r * 3 + c] = g.direction[c][r];  // glm is column-major
    image->SetDirectionMatrix(direction);
    vtkSmartPointer<vtkDataArray> scalars;
    scalars.TakeReference(vtkDataArray::CreateDataArray(vtkScalarType(s.scalarType)));
    scalars->SetNumberOfComponents(1);
    auto* bytes = const_cast<std::byte*>(s.frames[k]->data());
    scalars->SetVoidArray(bytes, vtkIdType(g.voxelCount()), 1 /* the caller keeps the memory */);
    scalars->SetName("scalars");
    image->GetPointData()->SetScalars(scalars);
    return image;
}

}  // namespace

struct VtkVolumeView::Pipeline {
    std::function<void()> makeCurrent;
    ivec2 size;
    std::vector<vtkSmartPointer<vtkImageData>> frames;
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkGPUVolumeRayCastMapper> mapper;
    vtkNew<vtkVolume> volume;
    vtkNew<vtkVolumeProperty> property;
    vtkNew<vtkColorTransferFunction> colour;
    vtkNew<vtkPiecewiseFunction> opacity;
    vtkNew<vtkCallbackCommand> contextEvents;

    // The window asks its owner to make the context current and whether it is.
    static void onContextEvent(vtkObject*, unsigned long event, void* self, void* callData) {
        auto* p = static_cast<Pipeline*>(self);
        if (event == vtkCommand::WindowMakeCurrentEvent) p->makeCurrent();
        if (event == vtkCommand::WindowIsCurrentEvent) *static_cast<bool*>(callData) = true;  // one context, one thread
    }
};

VtkVolumeView::VtkVolumeView(const Scene& scene, ivec2 size, std::function<void()> makeCurrent)
    : p_(std::make_unique<Pipeline>()) {
    if (scene.volumes.empty()) throw std::invalid_argument("VTK peer: the scene has no volume");
    const VolumeLayer& layer = scene.volumes[0];
    const VolumeSequence& seq = *layer.sequence;
    if (seq.components != 1) throw std::invalid_argument("VTK peer: only scalar volumes");
    p_->makeCurrent = std::move(makeCurrent);
    p_->size = size;
    for (std::size_t k = 0; k < seq.frameCount(); ++k) p_->frames.push_back(imageOfFrame(seq, k));

    // VTK classifies raw scalars; the layer's control points are in physical values.
    const double slope = seq.rescaleSlope, intercept = seq.rescaleIntercept;
    for (const ControlPoint& c : layer.transferFunction.points) {
        const double raw = (c.value - intercept) / slope;
        p_->colour->AddRGBPoint(raw, c.rgba.r, c.rgba.g, c.rgba.b);
        p_->opacity->AddPoint(raw, c.rgba.a * layer.opacity);
    }
    p_->property->SetColor(p_->colour);
    p_->property->SetScalarOpacity(p_->opacity);
    p_->property->SetScalarOpacityUnitDistance(layer.transferFunction.unitDistanceMm);
    p_->property->SetInterpolationTypeToLinear();
    p_->property->ShadeOff();

    p_->mapper->SetBlendModeToComposite();
    p_->mapper->SetAutoAdjustSampleDistances(0);
    p_->mapper->SetSampleDistance(float(scene.stepMm()));
    p_->mapper->SetUseJittering(0);
    p_->mapper->SetInputData(p_->frames[0]);
    p_->volume->SetMapper(p_->mapper);
    p_->volume->SetProperty(p_->property);

    p_->renderer->AddVolume(p_->volume);
    p_->renderer->SetBackground(scene.render.background.x, scene.render.background.y, scene.render.background.z);
    vtkCamera* camera = p_->renderer->GetActiveCamera();
    const Camera& c = scene.camera;
    camera->SetPosition(c.eye.x, c.eye.y, c.eye.z);
    camera->SetFocalPoint(c.target.x, c.target.y, c.target.z);
    camera->SetViewUp(c.up.x, c.up.y, c.up.z);
    camera->SetViewAngle(c.fovYDegrees);  // vertical, as fusion::Camera's
    camera->OrthogonalizeViewUp();
    p_->renderer->ResetCameraClippingRange();

    p_->contextEvents->SetClientData(p_.get());
    p_->contextEvents->SetCallback(&Pipeline::onContextEvent);
    p_->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, p_->contextEvents);
    p_->window->AddObserver(vtkCommand::WindowIsCurrentEvent, p_->contextEvents);
    p_->window->SetOwnContext(0);
    p_->window->SetMultiSamples(0);
    p_->window->SetSize(size.x, size.y);
    p_->window->SetFrameBlitModeToNoBlit();  // there is no default framebuffer: VTK keeps its FBO
    p_->window->AddRenderer(p_->renderer);
    p_->window->SetReadyForRendering(true);
    p_->window->SetIsCurrent(true);
    p_->window->SetMapped(1);
    if (!p_->window->InitializeFromCurrentContext())
        throw render::ContextError("VTK peer: vtkGenericOpenGLRenderWindow could not use the current context");
}

VtkVolumeView::~VtkVolumeView() {
    p_->makeCurrent();
    p_->window->Finalize();
}

std::string VtkVolumeView::version() {
    return std::string("VTK ") + vtkVersion::GetVTKVersion() + " vtkGPUVolumeRayCastMapper";
}

std::size_t VtkVolumeView::frameCount() const { return p_->frames.size(); }

void VtkVolumeView::showFrame(std::size_t k) { p_->mapper->SetInputData(p_->frames.at(k)); }

void VtkVolumeView::render() {
    p_->renderer->ResetCameraClippingRange();
    p_->window->Render();
}

RgbaImage VtkVolumeView::read() {
    const int w = p_->size.x, h = p_->size.y;
    vtkNew<vtkUnsignedCharArray> pixels;
    p_->window->GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, pixels);
    RgbaImage image(w, h);
    if (pixels->GetNumberOfTuples() != vtkIdType(w) * h)
        throw render::ContextError("VTK peer: VTK's picture could not be read back");
    // VTK's rows run bottom-up (GL convention); RgbaImage's top-down.
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* from = pixels->GetPointer((vtkIdType(h - 1 - y) * w + x) * 4);
            std::uint8_t* to = image.at(x, y);
            for (int c = 0; c < 3; ++c) to[c] = from[c];
            to[3] = 255;
        }
    return image;
}

}  // namespace phasecast::bench
