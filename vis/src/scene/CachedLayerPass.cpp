// Renders an overlay layer into a texture when it changes and composites the texture every frame.
#include "scene/CachedLayerPass.h"

#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderUtilities.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <chrono>
#include <string>
#include <utility>

namespace seastate::vis::detail {

vtkStandardNewMacro(CachedLayerPass);

CachedLayerPass::CachedLayerPass() = default;

CachedLayerPass::~CachedLayerPass() = default;

void CachedLayerPass::setDelegate(vtkRenderPass* delegate) {
    m_delegate = delegate;
    m_stale = true;
}

void CachedLayerPass::setRegions(std::vector<std::array<int, 4>> regions) {
    m_regions = std::move(regions);
}

void CachedLayerPass::Render(const vtkRenderState* s) {
    NumberOfRenderedProps = 0;
    vtkRenderer* renderer = s->GetRenderer();
    auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
    int width = 0;
    int height = 0;
    int x = 0;
    int y = 0;
    renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
    if (window == nullptr || m_delegate == nullptr || m_regions.empty() || width <= 0 ||
        height <= 0) {
        return;
    }
    if (m_texture == nullptr) {
        m_texture = vtkSmartPointer<vtkTextureObject>::New();
        m_texture->SetContext(window);
        m_texture->SetMinificationFilter(vtkTextureObject::Nearest);
        m_texture->SetMagnificationFilter(vtkTextureObject::Nearest);
        m_texture->SetWrapS(vtkTextureObject::ClampToEdge);
        m_texture->SetWrapT(vtkTextureObject::ClampToEdge);
        m_framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
        m_framebuffer->SetContext(window);
    }
    if (m_stale || m_texture->GetWidth() != static_cast<unsigned>(width) ||
        m_texture->GetHeight() != static_cast<unsigned>(height)) {
        renderDelegate(s, window, width, height);
        m_stale = false;
    }
    composite(window, x, y, width, height);
}

void CachedLayerPass::renderDelegate(const vtkRenderState* s, vtkOpenGLRenderWindow* window,
                                     int width, int height) {
    // The layers drawn before are rasterised first (a software rasteriser does so at the next
    // framebuffer change anyway), so the time measured is the layer's own.
    window->WaitForCompletion();
    const auto start = std::chrono::steady_clock::now();
    vtkOpenGLState* state = window->GetState();
    if (m_texture->GetWidth() != static_cast<unsigned>(width) ||
        m_texture->GetHeight() != static_cast<unsigned>(height)) {
        m_texture->Allocate2D(static_cast<unsigned>(width), static_cast<unsigned>(height), 4,
                              VTK_UNSIGNED_CHAR);
    }
    state->PushFramebufferBindings();
    m_framebuffer->Bind();
    m_framebuffer->AddColorAttachment(0, m_texture);
    m_framebuffer->ActivateDrawBuffer(0);
    {
        const vtkOpenGLState::ScopedglViewport viewport(state);
        const vtkOpenGLState::ScopedglScissor scissor(state);
        const vtkOpenGLState::ScopedglClearColor clearColor(state);
        state->vtkglViewport(0, 0, width, height);
        state->vtkglScissor(0, 0, width, height);
        state->vtkglClearColor(0.0F, 0.0F, 0.0F, 0.0F);
        state->vtkglClear(GL_COLOR_BUFFER_BIT);
        vtkRenderState inner(s->GetRenderer());
        inner.SetPropArrayAndCount(s->GetPropArray(), s->GetPropArrayCount());
        inner.SetFrameBuffer(m_framebuffer);
        m_delegate->Render(&inner);
        NumberOfRenderedProps += m_delegate->GetNumberOfRenderedProps();
    }
    state->PopFramebufferBindings();
    window->WaitForCompletion();
    ++m_delegateRenders;
    m_delegateSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void CachedLayerPass::composite(vtkOpenGLRenderWindow* window, int x, int y, int width,
                                int height) {
    if (m_quad == nullptr) {
        std::string shader = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
        vtkShaderProgram::Substitute(shader, "//VTK::FSQ::Decl",
                                     "uniform sampler2D layer;\n//VTK::FSQ::Decl");
        vtkShaderProgram::Substitute(shader, "//VTK::FSQ::Impl",
                                     "gl_FragData[0] = texture(layer, texCoord);");
        m_quad = std::make_unique<vtkOpenGLQuadHelper>(window, nullptr, shader.c_str(), nullptr);
    } else {
        window->GetShaderCache()->ReadyShaderProgram(m_quad->Program);
    }
    if (m_quad->Program == nullptr || m_quad->Program->GetCompiled() == 0) {
        vtkErrorMacro("the overlay compositing shader did not compile");
        return;
    }
    vtkOpenGLState* state = window->GetState();
    const vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    const vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    const vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
    const vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
    const vtkOpenGLState::ScopedglViewport viewport(state);
    const vtkOpenGLState::ScopedglScissor scissor(state);
    state->vtkglEnable(GL_BLEND);
    // The texture's colours are premultiplied by their alpha.
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglViewport(x, y, width, height);
    m_texture->Activate();
    m_quad->Program->SetUniformi("layer", m_texture->GetTextureUnit());
    for (const auto& region : m_regions) {
        state->vtkglScissor(x + region[0], y + region[1], region[2], region[3]);
        m_quad->Render();
    }
    m_texture->Deactivate();
}

void CachedLayerPass::ReleaseGraphicsResources(vtkWindow* window) {
    if (m_delegate != nullptr) {
        m_delegate->ReleaseGraphicsResources(window);
    }
    if (m_quad != nullptr) {
        m_quad->ReleaseGraphicsResources(window);
        m_quad.reset();
    }
    if (m_framebuffer != nullptr) {
        m_framebuffer->ReleaseGraphicsResources(window);
    }
    if (m_texture != nullptr) {
        m_texture->ReleaseGraphicsResources(window);
    }
    m_texture = nullptr;
    m_framebuffer = nullptr;
    m_stale = true;
}

} // namespace seastate::vis::detail
