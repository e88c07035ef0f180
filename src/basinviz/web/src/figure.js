// A figure of the 3D view for papers, exactly `width` × `height` pixels: a title line (system and
// parameters), the view rendered at that resolution (ticked axes, triad and scale bar included) and the basin
// legend with volume fractions beside it — the layout of the CLI's slice figure (render.py).

const BG = '#0e1116', FG = '#dfe5ee', DIM = '#8d98a8';

/** Split `width` × `height` into the title band, the view and the legend column. */
export function figureLayout(width, height) {
  const title = Math.max(28, Math.round(0.055 * height));
  const legend = Math.max(200, Math.round(0.27 * width));
  return { title, legend, view: { x: 0, y: title, w: width - legend, h: height - title } };
}

/** The figure canvas. `renderView(w, h)` draws the 3D view at w × h and returns {canvas, scale: {length, px}};
 *  `rows`: [{color, name, fraction}] of the shown labels. */
export function composeFigure({ width, height, title, rows, renderView }) {
  const L = figureLayout(width, height);
  const out = document.createElement('canvas');
  out.width = width; out.height = height;
  const ctx = out.getContext('2d');
  ctx.fillStyle = BG;
  ctx.fillRect(0, 0, width, height);
  const { canvas, scale } = renderView(L.view.w, L.view.h);
  ctx.drawImage(canvas, 0, 0, canvas.width, canvas.height, L.view.x, L.view.y, L.view.w, L.view.h);
  const fs = Math.max(12, Math.round(L.title * 0.5));
  const font = (px, w = 400) => `${w} ${px}px "Inter", "Segoe UI", system-ui, sans-serif`;
  ctx.fillStyle = FG; ctx.textBaseline = 'middle';
  let tf = fs;  // a long parameter list gets a smaller font (down to 60 %) before it is squeezed
  do { ctx.font = font(tf, 600); tf -= 1; } while (tf > 0.6 * fs && ctx.measureText(title).width > width - 2 * fs);
  ctx.fillText(title, Math.round(fs * 0.8), Math.round(L.title / 2), width - 2 * fs);
  // scale bar, bottom right of the view
  if (scale) {
    const sx = L.view.x + L.view.w - Math.round(fs * 1.2) - scale.px, sy = L.view.y + L.view.h - Math.round(fs * 2.2);
    ctx.strokeStyle = FG; ctx.lineWidth = Math.max(2, Math.round(fs / 8));
    ctx.beginPath();
    ctx.moveTo(sx, sy - fs * 0.4); ctx.lineTo(sx, sy); ctx.lineTo(sx + scale.px, sy); ctx.lineTo(sx + scale.px, sy - fs * 0.4);
    ctx.stroke();
    ctx.font = font(Math.round(fs * 0.8)); ctx.textAlign = 'center';
    ctx.fillText(String(+scale.length.toPrecision(3)), sx + scale.px / 2, sy + fs * 0.8);
    ctx.textAlign = 'left';
  }
  // legend
  const lx = L.view.w + Math.round(fs * 0.6), sw = Math.round(fs * 0.9), lh = Math.round(fs * 1.7);
  let y = L.title + Math.round(fs * 0.8);
  ctx.font = font(Math.round(fs * 0.7), 600); ctx.fillStyle = DIM;
  ctx.fillText('BASINS · VOLUME', lx, y);
  y += lh;
  const small = Math.round(fs * 0.72);
  for (const r of rows) {
    if (y > height - lh / 2) break;
    ctx.fillStyle = r.color;
    ctx.fillRect(lx, y - sw / 2, sw, sw);
    ctx.strokeStyle = '#000'; ctx.lineWidth = 1; ctx.strokeRect(lx + 0.5, y - sw / 2 + 0.5, sw - 1, sw - 1);
    ctx.fillStyle = FG; ctx.font = font(small);
    const vol = r.fraction === undefined ? '' : `${(100 * r.fraction).toFixed(r.fraction < 0.01 ? 2 : 1)} %`;
    const maxW = width - lx - sw - Math.round(fs * 0.6) - ctx.measureText('100.0 %').width - fs;
    const lines = wrap(ctx, r.name, maxW);
    lines.forEach((t, i) => ctx.fillText(t, lx + sw + Math.round(fs * 0.4), y + i * small * 1.2));
    ctx.textAlign = 'right';
    ctx.fillText(vol, width - Math.round(fs * 0.5), y);
    ctx.textAlign = 'left';
    y += lh + (lines.length - 1) * small * 1.2;
  }
  return out;
}

/** `text` in at most two lines of width `maxW` (words kept whole; the second line cut with '…'). */
function wrap(ctx, text, maxW) {
  if (ctx.measureText(text).width <= maxW) return [text];
  const words = text.split(' ');
  let first = '';
  while (words.length && ctx.measureText(first ? `${first} ${words[0]}` : words[0]).width <= maxW) {
    first = first ? `${first} ${words.shift()}` : words.shift();
  }
  if (!first) first = words.shift();
  let rest = words.join(' ');
  if (rest && ctx.measureText(rest).width > maxW) {
    while (rest.length > 1 && ctx.measureText(`${rest}…`).width > maxW) rest = rest.slice(0, -1);
    rest = `${rest}…`;
  }
  return rest ? [first, rest] : [first];
}
