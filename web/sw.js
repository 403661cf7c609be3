// Five-Bar Lab service worker: the app shell is cached on the first visit and then served
// cache-first, so the lab loads and runs with the network off.
// BUILD is replaced at build time by a content hash of the site (cmake/FivebarWebAssets.cmake):
// every new build is a new service worker with a new cache name; on activation it deletes the
// caches of older builds (names starting with PREFIX) and takes control of open pages.
'use strict';
const BUILD = '__FIVEBAR_BUILD__';
const PREFIX = 'fivebar-shell-';
const CACHE = PREFIX + BUILD;
const SHELL = ['./', 'index.html', 'boot.js', 'fileio.js', 'textproxy.js', 'a11y.js', 'style.css', 'fivebar.js', 'fivebar.wasm',
               'manifest.webmanifest', 'icon.svg', 'icon-192.png', 'icon-512.png'];

self.addEventListener('install', (event) => {
  // cache: 'reload' bypasses the HTTP cache, so the shell is this build's bytes.
  event.waitUntil(caches.open(CACHE)
    .then((cache) => cache.addAll(SHELL.map((u) => new Request(u, { cache: 'reload' }))))
    .then(() => self.skipWaiting()));
});

self.addEventListener('activate', (event) => {
  event.waitUntil(caches.keys()
    .then((names) => Promise.all(names.filter((n) => n.startsWith(PREFIX) && n !== CACHE)
                                      .map((n) => caches.delete(n))))
    .then(() => self.clients.claim()));
});

self.addEventListener('fetch', (event) => {
  const req = event.request;
  if (req.method !== 'GET' || new URL(req.url).origin !== self.location.origin) return;
  const navigate = req.mode === 'navigate';
  event.respondWith((async () => {
    const cache = await caches.open(CACHE);
    // Navigations ignore the query; the fragment (#v1=… permalinks) never reaches here.
    const hit = await cache.match(req, { ignoreSearch: navigate });
    if (hit) return hit;
    try {
      return await fetch(req);
    } catch (err) {
      const shell = navigate ? await cache.match('index.html') : undefined;
      if (shell) return shell;
      throw err;
    }
  })());
});

// The page may ask which build serves it (tests, an "about" line).
self.addEventListener('message', (event) => {
  if (event.data === 'fivebar-build' && event.ports && event.ports[0]) event.ports[0].postMessage(BUILD);
});
