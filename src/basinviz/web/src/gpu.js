// What draws the page's WebGL: a GPU, or a software rasteriser (SwiftShader, llvmpipe, Mesa's softpipe, WARP)
// that runs every frame on the CPU, often on the page's own cores. The viewer draws differently on the second
// (scene.js: no multisampling, pixel ratio 1, frames paced by what they cost).

const SOFTWARE = /swiftshader|llvmpipe|softpipe|software|microsoft basic render/i;

/** The WebGL renderer string (unmasked where the browser allows it), or '' when there is no WebGL. */
export function rendererName() {
  const c = document.createElement('canvas');
  const gl = c.getContext('webgl2') || c.getContext('webgl');
  if (!gl) return '';
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER) || '');
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();  // the probe's context is not kept (browsers cap live contexts)
  return name;
}

/** Whether a renderer string names a software rasteriser. */
export function isSoftware(name) { return SOFTWARE.test(name || ''); }

/** The drawing mode of this page: `?gl=software` / `?gl=gpu` in the page's URL choose it (tests, or a user
 *  who knows better), otherwise the renderer string decides. Returns {software, renderer}. */
export function glMode(search = (typeof location !== 'undefined' ? location.search : '')) {
  const forced = new URLSearchParams(search).get('gl');
  const renderer = rendererName();
  const software = forced === 'software' ? true : forced === 'gpu' ? false : isSoftware(renderer);
  return { software, renderer };
}
