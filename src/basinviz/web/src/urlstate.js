// The URL fragment carries the view state so that a link reproduces it.
// The page writes the fragment with history.replaceState (no 'hashchange'); a fragment that changes
// otherwise (a link pasted or followed in this tab, back/forward) reloads the page, which applies it.
let written = null;
if (typeof window !== 'undefined') {
  window.addEventListener('hashchange', () => { if (location.hash !== written) location.reload(); });
}

export function readState() {
  const h = location.hash.replace(/^#/, '');
  if (!h) return {};
  try {
    const p = new URLSearchParams(h);
    const s = p.get('s');
    return s ? JSON.parse(decodeURIComponent(atob(s))) : {};
  } catch (e) {
    console.info('ignoring malformed view state in the URL:', e.message);
    return {};
  }
}

export function writeState(obj) {
  const s = btoa(encodeURIComponent(JSON.stringify(obj)));
  history.replaceState(null, '', `${location.pathname}${location.search}#s=${s}`);
  written = location.hash;
}

/** Replace some top-level fields of the state in the URL, keeping the others. */
export function patchState(fields) {
  writeState({ ...readState(), ...fields });
}
