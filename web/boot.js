// Boots Five-Bar Lab: checks WebGL2, configures the emscripten Module, loads index.js,
// and turns any failure into a clear message instead of a blank page.
// (External file rather than an inline script, so the page's CSP allows only 'self'.)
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
    if (!('serviceWorker' in navigator) || !window.isSecureContext) return;
    navigator.serviceWorker.register('sw.js').catch(function (e) {
      console.warn('Five-Bar Lab works online only: the offline cache is unavailable (' + e + ')');
    });
  }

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

  var script = document.createElement('script');
  script.src = 'fivebar.js';
  script.async = true;
  script.onerror = function () {
    fail('Could not load the simulator (fivebar.js). Check the connection and reload.');
  };
  document.body.appendChild(script);
})();
