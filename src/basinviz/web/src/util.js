// Small DOM and formatting helpers.
export const $ = (sel) => document.querySelector(sel);

export function fmtInt(n) { return Math.round(n || 0).toLocaleString('en-US'); }

export function fmtBytes(n) {
  if (n < 1024) return `${n} B`;
  if (n < 1024 * 1024) return `${(n / 1024).toFixed(1)} KB`;
  return `${(n / 1024 / 1024).toFixed(2)} MB`;
}

/** Call `fn` at most every `ms` milliseconds, always with a final trailing call. */
export function throttle(fn, ms) {
  let last = 0, timer = null;
  return (...args) => {
    const now = performance.now();
    clearTimeout(timer);
    if (now - last >= ms) { last = now; fn(...args); }
    else timer = setTimeout(() => { last = performance.now(); fn(...args); }, ms - (now - last));
  };
}

let toastTimer = null;
export function toast(text, kind = 'error') {
  const el = $('#toast');
  el.textContent = text;
  el.className = kind === 'info' ? 'info' : '';
  el.hidden = false;
  clearTimeout(toastTimer);
  toastTimer = setTimeout(() => { el.hidden = true; }, kind === 'info' ? 3500 : 6000);
}
