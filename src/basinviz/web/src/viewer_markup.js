// The viewer's markup for pages other than the web app (the one-file figure, the notebook widget): the 3D view and
// the view panel with the element ids viewer.js looks up (the web app's index.html holds the same elements among
// its own). Styled by basinviz.css.

/** The top bar, the view and the view panel. `exports`: show the GLB / PLY buttons; `title`: the system line;
 *  `fullSlice`: the page can compute full slices (a kernel behind it: the Res select and "Compute full slice"),
 *  else `note` says what the page cannot do (the figure: no classifier, so no full slices or orbits). */
export function viewerMarkup({ title = '', exports = true, hint = 'drag: rotate · right-drag: pan · wheel: zoom',
  fullSlice = false, note = '' } = {}) {
  const esc = (t) => String(t).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
  return `
<header id="topbar">
  <div class="brand"><span class="logo">◐</span> basinviz <span class="sub" id="sysTitle">${esc(title)}</span></div>
  <div class="actions">
    <span id="sTri" class="pill on" title="triangles drawn"></span>
    <button id="btnShot" title="save a PNG of the 3D view">Screenshot</button>
    <select id="figSize" title="size of the figure PNG in pixels"><option>1200x800</option><option selected>1600x1200</option><option>2400x1600</option><option>3200x2400</option></select>
    <button id="btnFigure" title="save a figure PNG at the chosen size: the 3D view with axes, scale bar and the basin legend">Figure</button>
    ${exports ? `<button id="btnGlb" title="download the model as glTF binary (one mesh per basin)">GLB</button>
    <button id="btnPly" title="download the model as PLY (vertex colours of the basins)">PLY</button>` : ''}
  </div>
</header>
<main>
  <div id="view">
    <canvas id="gl"></canvas>
    <div id="hint">${esc(hint)}</div>
    <div id="toast" hidden></div>
  </div>
  <aside id="right" class="panel">
    <section>
      <h2>Basins</h2>
      <table id="legend"><thead><tr><th></th><th>attractor</th><th>volume</th><th>opacity</th></tr></thead><tbody></tbody></table>
      <label>Domain boundary
        <select id="boundaryMode"><option value="on">on</option><option value="transparent">transparent</option><option value="off">off</option></select>
      </label>
      <label class="check"><input type="checkbox" id="showGlyphs" checked> attractor glyphs</label>
      <label class="check" title="ticked axes with the system's variable names, orientation triad and scale bar"><input type="checkbox" id="showAxes" checked> axes</label>
    </section>
    <section>
      <h2>Cutting plane</h2>
      <div class="row">
        <label>Axis <select id="sliceAxis"><option value="0">x</option><option value="1">y</option><option value="2" selected>z</option></select></label>
        <label class="check"><input type="checkbox" id="sliceOn"> show</label>
        <label class="check"><input type="checkbox" id="clipOn"> clip</label>
        <label class="check" title="fill the cut basins with their colours where the plane clips them"><input type="checkbox" id="capsOn" checked> caps</label>
      </div>
      <label>Position <output id="oSlice"></output><input id="inSlice" type="range" min="0" max="1" step="any" value="0.5"></label>
      <div class="row slicepos">
        <label for="numSlice" id="sliceName">z</label> =
        <input id="numSlice" type="number" step="any" title="the plane's position along its axis (a domain coordinate); Enter applies it">
        <span id="sliceRange" class="doc"></span>
      </div>
      <div id="sliceFrame">
        <span id="sliceV" class="axisv"></span>
        <canvas id="slice2d" width="256" height="256"></canvas>
        <span></span>
        <div class="axisu"><span id="sliceULo"></span><span id="sliceU"></span><span id="sliceUHi"></span></div>
      </div>
      <div class="row">${fullSlice ? `<label>Res <select id="sliceRes"><option>128</option><option selected>256</option><option>512</option></select></label>
        <button id="btnFullSlice" title="classify every pixel of the plane (the kernel computes it)">Compute full slice</button>` : ''}
        <button id="btnSlicePng">PNG</button></div>
      ${note ? `<div id="viewNote" class="doc">${esc(note)}</div>` : ''}
      <div id="sliceInfo" class="doc"></div>
    </section>
  </aside>
</main>`;
}

/** A toast in `root`'s #toast element (as util.toast does for the web app's document). */
export function rootToast(root) {
  let timer = null;
  return (text, kind = 'error') => {
    const el = root.querySelector('#toast');
    if (!el) return;
    el.textContent = text;
    el.className = kind === 'info' ? 'info' : '';
    el.hidden = false;
    clearTimeout(timer);
    timer = setTimeout(() => { el.hidden = true; }, kind === 'info' ? 3500 : 6000);
  };
}
