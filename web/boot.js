// Boots Five-Bar Lab: checks WebGL2, configures the emscripten Module, loads fivebar.js,
// and turns any failure into a clear message instead of a blank page.
// (External file rather than an inline script, so the page's CSP allows only 'self'.)
// The same file boots the single-file build (build/web/five-bar-lab.html, written by
// scripts/make_single_html.py): there the wasm is a base64 data block (#fivebar-wasm) and
// fivebar.js an inert text block (#fivebar-code) run as an inline script (allowed by its CSP
// hash); nothing is fetched and no service worker is registered (none works from file://).
'use strict';
(function () {
  var overlay = document.getElementById('overlay');
  var text = document.getElementById('overlay-text');
  var progress = document.getElementById('overlay-progress');

  function fail(message) {
    overlay.classList.remove('hidden');
    overlay.classList.add('error');
    text.textContent = message;
  }

  function hasWebGL2() {
    try {
      var c = document.createElement('canvas');
      return !!(window.WebGL2RenderingContext && c.getContext('webgl2'));
    } catch (e) {
      return false;
    }
  }

  if (typeof WebAssembly !== 'object') {
    fail('This browser cannot run WebAssembly, which Five-Bar Lab needs. ' +
         'Please use a current Chrome, Firefox, Edge or Safari.');
    return;
  }
  if (!hasWebGL2()) {
    fail('This browser or device has no WebGL2, which Five-Bar Lab needs to draw. ' +
         'Try a current browser, or enable hardware acceleration in its settings.');
    return;
  }

  // Offline use and install (web/sw.js): registered once the app runs, so the first visit
  // loads at full speed; the worker then caches the app shell for the next (offline) visit.
  function registerServiceWorker() {
    if (singleFile || location.protocol === 'file:') return;
    if (!('serviceWorker' in navigator) || !window.isSecureContext) return;
    navigator.serviceWorker.register('sw.js').catch(function (e) {
      console.warn('Five-Bar Lab works online only: the offline cache is unavailable (' + e + ')');
    });
  }

  var wasmBlock = document.getElementById('fivebar-wasm');
  var codeBlock = document.getElementById('fivebar-code');
  var singleFile = !!(wasmBlock && codeBlock);

  var canvas = document.getElementById('canvas');
  canvas.addEventListener('webglcontextlost', function (e) {
    e.preventDefault();
    fail('The graphics context was lost. Reload the page to continue.');
  }, false);
  canvas.addEventListener('contextmenu', function (e) { e.preventDefault(); });

  window.Module = {
    canvas: canvas,
    print: function (t) { console.log(t); },
    printErr: function (t) { console.warn(t); },
    setStatus: function (s) {
      var m = /\((\d+(?:\.\d+)?)\/(\d+)\)/.exec(s || '');
      if (m) { progress.value = 100 * Number(m[1]) / Number(m[2]); }
    },
    monitorRunDependencies: function () {},
    onAppReady: function () {
      overlay.classList.add('hidden');
      canvas.focus();
      registerServiceWorker();
    },
    onAbort: function (what) {
      fail('Five-Bar Lab stopped: ' + what + '. Reload the page to try again.');
    }
  };

  if (singleFile) {
    startSingleFile();
  } else {
    var script = document.createElement('script');
    script.src = 'fivebar.js';
    script.async = true;
    script.onerror = function () {
      fail('Could not load the simulator (fivebar.js). Check the connection and reload.');
    };
    document.body.appendChild(script);
  }

  // The single file: the wasm is gzip + base64 (it keeps the file under 1.5 MB), unpacked by the
  // browser's own DecompressionStream (no request: a Blob's stream), then fivebar.js runs.
  function startSingleFile() {
    var damaged = function (e) { fail('This copy of Five-Bar Lab is damaged (' + e + '). Copy the file again.'); };
    var bytes;
    try {
      var b64 = atob(wasmBlock.textContent.trim());
      bytes = new Uint8Array(b64.length);
      for (var i = 0; i < b64.length; i++) bytes[i] = b64.charCodeAt(i);
    } catch (e) {
      damaged(e);
      return;
    }
    var run = function (wasm) {
      window.Module.wasmBinary = wasm;  // emscripten instantiates it: no fetch of fivebar.wasm
      var script = document.createElement('script');
      script.textContent = codeBlock.textContent;  // allowed by its hash in the page's CSP
      document.body.appendChild(script);
    };
    if (wasmBlock.getAttribute('data-encoding') !== 'gzip') { run(bytes); return; }
    if (typeof DecompressionStream !== 'function') {
      fail('This browser is too old for the single-file Five-Bar Lab (it has no DecompressionStream). ' +
           'Please use a current Chrome, Edge, Firefox (113 or later) or Safari (16.4 or later).');
      return;
    }
    new Response(new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'))).arrayBuffer()
      .then(function (buf) { run(new Uint8Array(buf)); }, damaged);
  }
})();
