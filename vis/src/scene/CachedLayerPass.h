// A render pass for an overlay layer that changes far less often than the frame: it renders its
// delegate into a texture only when told the content changed (or the viewport was resized) and
// otherwise composites that texture over the frame, only inside the regions that hold content.
// The texture holds premultiplied colours, so compositing it gives the pixels drawing directly
// would have given.
#pragma once

#include <vtkRenderPass.h>
#include <vtkSmartPointer.h>

#include <array>
#include <memory>
#include <vector>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;

namespace seastate::vis::detail {

class CachedLayerPass : public vtkRenderPass {
public:
    static CachedLayerPass* New();
    vtkTypeMacro(CachedLayerPass, vtkRenderPass)
    CachedLayerPass(const CachedLayerPass&) = delete;
    CachedLayerPass& operator=(const CachedLayerPass&) = delete;

    /// The pass that draws the layer's props (a vtkDefaultPass for 2D actors).
    void setDelegate(vtkRenderPass* delegate);
    /// The next Render draws the delegate again.
    void invalidate() { m_stale = true; }
    /// Pixel rectangles {x, y, width, height} of the viewport, origin bottom left, outside which
    /// the layer is transparent. With none the layer draws nothing.
    void setRegions(std::vector<std::array<int, 4>> regions);
    /// How many times the delegate has drawn the layer so far, and the wall-clock seconds it took.
    int delegateRenders() const { return m_delegateRenders; }
    double delegateSeconds() const { return m_delegateSeconds; }

    void Render(const vtkRenderState* s) override;
    void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
    CachedLayerPass();
    ~CachedLayerPass() override;

private:
    void renderDelegate(const vtkRenderState* s, vtkOpenGLRenderWindow* window, int width,
                        int height);
    void composite(vtkOpenGLRenderWindow* window, int x, int y, int width, int height);

    vtkSmartPointer<vtkRenderPass> m_delegate;
    vtkSmartPointer<vtkOpenGLFramebufferObject> m_framebuffer;
    vtkSmartPointer<vtkTextureObject> m_texture;
    std::unique_ptr<vtkOpenGLQuadHelper> m_quad;
    std::vector<std::array<int, 4>> m_regions;
    bool m_stale = true;
    int m_delegateRenders = 0;
    double m_delegateSeconds = 0.0;
};

} // namespace seastate::vis::detail
