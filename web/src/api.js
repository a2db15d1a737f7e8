// @ts-check
// The service's HTTP API as the page uses it: JSON in and out, the API key
// (when the server has one) asked for once and sent as a Bearer token. The
// answers are typed by api_types.d.ts, generated from the served OpenAPI
// document, and tsc checks this file and plan_timeline.js against it.

/** @typedef {import('./api_types').components['schemas']} Schemas */
/** @typedef {import('./api_types').operations} Operations */

const KEY_STORAGE = 'reachgraph.apiKey';

export class ApiError extends Error {
  constructor(status, problem) {
    super(problem && problem.detail ? `${problem.title}: ${problem.detail}` : `HTTP ${status}`);
    this.status = status;
    this.problem = problem;
  }
}

export class Api {
  // askKey: async () => string | null, called when the server answers 401.
  constructor(askKey) {
    this.askKey = askKey;
    this.key = sessionStorage.getItem(KEY_STORAGE) || '';
  }

  async request(method, path, body) {
    for (let attempt = 0; attempt < 3; ++attempt) {
      const headers = { Accept: 'application/json' };
      if (this.key) headers.Authorization = `Bearer ${this.key}`;
      if (body !== undefined) headers['Content-Type'] = 'application/json';
      const response = await fetch(path, {
        method,
        headers,
        body: body === undefined ? undefined : typeof body === 'string' ? body : JSON.stringify(body),
      });
      if (response.status === 401) {
        const key = await this.askKey(this.key !== '');
        if (key === null) throw new ApiError(401, await response.json().catch(() => null));
        this.key = key;
        sessionStorage.setItem(KEY_STORAGE, key);
        continue;
      }
      const text = await response.text();
      const document = text && (response.headers.get('Content-Type') || '').includes('json')
        ? JSON.parse(text) : text;
      if (!response.ok) throw new ApiError(response.status, typeof document === 'object' ? document : null);
      return document;
    }
    throw new ApiError(401, null);
  }

  /** @returns {Promise<{cells: {name: string}[]}>} */
  cells() { return this.request('GET', '/v1/cells'); }
  /** @param {string} name */
  cell(name) { return this.request('GET', `/v1/cells/${encodeURIComponent(name)}`); }
  /**
   * @param {string} requestText
   * @returns {Promise<Schemas['Job']>}
   */
  submit(requestText) { return this.request('POST', '/v1/plans', requestText); }
  /**
   * @param {string} id
   * @param {number} [waitSeconds]
   * @returns {Promise<Operations['getPlan']['responses'][200]['content']['application/json']>}
   */
  job(id, waitSeconds) {
    const wait = waitSeconds ? `?wait=${waitSeconds}` : '';
    return this.request('GET', `/v1/plans/${id}${wait}`);
  }
  /**
   * @param {string} id
   * @returns {Promise<Operations['getPlanRequest']['responses'][200]['content']['application/json']>}
   */
  jobRequest(id) { return this.request('GET', `/v1/plans/${id}/request`); }
  /**
   * @param {number} limit
   * @returns {Promise<{jobs: Schemas['Job'][], next_cursor?: string}>}
   */
  jobs(limit) { return this.request('GET', `/v1/plans?limit=${limit}`); }
}
