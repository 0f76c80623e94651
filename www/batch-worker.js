// Runs a large CSV batch off the page's main thread (app.js sends batches
// of more than WORKER_LINES lines here, so the page stays responsive and can
// cancel): the same convertBatch, posting progress as it goes. Cancelling
// terminates the worker.
import init, * as rk from './pkg/toolkit/rotkit.js';
import { convertBatch, shownBatch } from './batch.js';

const ready = init();

self.onmessage = async (event) => {
  const { file, opts } = event.data;
  try {
    // A large file opened is sent as the File: read here, off the page's thread.
    const text = file ? await file.text() : event.data.text;
    await ready;
    const result = convertBatch(rk, text, opts, (done, total) => self.postMessage({ type: 'progress', done, total }));
    self.postMessage({ type: 'done', result: shownBatch(result) });
  } catch (e) {
    self.postMessage({ type: 'error', message: e && e.message ? e.message : String(e) });
  }
};
