// Usage: node validate_responses.mjs PORT SCHEMAS_DIR EXAMPLES_DIR
// Real responses of a running reachgraph-server, validated with ajv against
// schemas/: jobs and results, problems, the request examples themselves, and
// the OpenAPI document the server serves. Prints "N passed, N failed".
import { readFileSync } from "node:fs";
import Ajv2020 from "ajv/dist/2020.js";
import addFormats from "ajv-formats";

const [port, schemas, examples] = process.argv.slice(2);
const base = `http://127.0.0.1:${port}`;
const ajv = new Ajv2020({ allErrors: true, strict: false });
addFormats(ajv);
for (const name of ["problem", "request", "result", "job"]) {
  ajv.addSchema(JSON.parse(readFileSync(`${schemas}/${name}.schema.json`, "utf8")));
}
let passed = 0;
let failed = 0;
function expectValid(label, schemaId, document) {
  const validate = ajv.getSchema(schemaId);
  if (validate(document)) {
    passed++;
  } else {
    failed++;
    console.log(`FAIL ${label}: ${ajv.errorsText(validate.errors)}`);
  }
}
function expect(label, condition) {
  if (condition) passed++;
  else {
    failed++;
    console.log(`FAIL ${label}`);
  }
}
async function call(method, path, body) {
  const response = await fetch(base + path, {
    method,
    headers: body === undefined ? {} : { "Content-Type": "application/json" },
    body,
    signal: AbortSignal.timeout(120_000),  // bounded: the server holds an answer 60 s at most
  });
  const text = await response.text();
  return { status: response.status, type: response.headers.get("content-type") || "", text };
}

for (const name of ["experiment1", "experiment2", "clutter25", "inline_cell", "panda_cell", "tray"]) {
  const request = JSON.parse(readFileSync(`${examples}/${name}.json`, "utf8"));
  expectValid(`example ${name} is a valid request`, "urn:reachgraph:schema:request", request);
}
for (const name of ["experiment1", "inline_cell", "panda_cell", "tray"]) {
  const body = readFileSync(`${examples}/${name}.json`, "utf8");
  const submitted = await call("POST", "/v1/plans?wait=60", body);
  expect(`${name}: 201`, submitted.status === 201);
  const job = JSON.parse(submitted.text);
  expectValid(`${name}: the job`, "urn:reachgraph:schema:job", job);
  expectValid(`${name}: the result`, "urn:reachgraph:schema:result", job.result);
  const polled = await call("GET", `/v1/plans/${job.id}`);
  expectValid(`${name}: the polled job`, "urn:reachgraph:schema:job", JSON.parse(polled.text));
}
const problems = [
  ["POST", "/v1/plans", "{}"],
  ["POST", "/v1/plans", "{\"cell\": "],
  ["GET", "/v1/plans/0123456789abcdef0123456789abcdef"],
  ["GET", "/no/such/route"],
  ["POST", "/v1/validate", "{\"cell\": \"dual_ur5\", \"objects\": [], \"targets\": [], \"x\": 1}"],
];
for (const [method, path, body] of problems) {
  const response = await call(method, path, body);
  expect(`${method} ${path}: problem+json`, response.type.startsWith("application/problem+json"));
  const problem = JSON.parse(response.text);
  expectValid(`${method} ${path}: the problem`, "urn:reachgraph:schema:problem", problem);
  expect(`${method} ${path}: status matches`, problem.status === response.status);
}
const openapi = JSON.parse((await call("GET", "/v1/openapi.json")).text);
expect("openapi 3.1", openapi.openapi === "3.1.0");
expect("openapi has the plan routes", "/v1/plans" in openapi.paths && "/v1/plans/{id}/graph" in openapi.paths);
// The served document is self-contained: its components compile with refs
// into the document alone (no schema ids, no files).
const served = new Ajv2020({ strict: false });
addFormats(served);
served.addSchema({ $id: "urn:reachgraph:openapi", components: openapi.components });
for (const name of Object.keys(openapi.components.schemas)) {
  let compiles = false;
  try {
    compiles = typeof served.compile({ $ref: `urn:reachgraph:openapi#/components/schemas/${name}` }) === "function";
  } catch (error) {
    console.log(`openapi component ${name}: ${error.message}`);
  }
  expect(`openapi component ${name} compiles`, compiles);
}
console.log(`schema: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
