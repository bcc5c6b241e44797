// SPDX-License-Identifier: Apache-2.0
//
// The EDL-HIL plugin for NASA Open MCT (docs/gds.md). Reads the bridge's /dictionary.json (generated
// from the one description of the messages, idl/gen/edlgen.py) and builds: an object tree grouped
// by module, a simulated-time time system with a clock driven by the samples, a historical
// telemetry provider (GET /history) and a real-time one (a WebSocket per message), and a default
// display layout (altitude, velocity, g-load, dynamic pressure when replayed, bank command
// against bank, guidance phase). Plain browser JavaScript, no build step.
'use strict';

(function () {
  const NS = 'edl';
  const TIME_KEY = 'sim';
  const INTEGER_TYPES = ['u8', 'u32', 'i32', 'i64'];

  async function fetchJson(path) {
    const r = await fetch(path);
    const body = await r.json();
    if (!r.ok) {
      throw new Error(`${path}: ${body.error || r.status}`);
    }
    return body;
  }

  // Simulated seconds, the time system's format.
  const SIM_FORMAT = {
    key: 'sim.seconds',
    format: (v) => (v === undefined || v === null ? '' : Number(v).toFixed(2)),
    parse: (text) => (typeof text === 'number' ? text : parseFloat(text)),
    validate: (text) => !Number.isNaN(parseFloat(text))
  };

  // A clock that ticks with the newest sample's simulated time.
  class SimClock {
    constructor() {
      this.key = 'sim.clock';
      this.name = 'Simulated time (bridge)';
      this.cssClass = 'icon-clock';
      this.description = 'Ticks with the simulated time of the newest sample from the bus';
      this.listeners = {};
      this.now = 0;
    }
    on(event, fn) {
      (this.listeners[event] = this.listeners[event] || []).push(fn);
    }
    off(event, fn) {
      this.listeners[event] = (this.listeners[event] || []).filter((f) => f !== fn);
    }
    currentValue() {
      return this.now;
    }
    tick(t) {
      if (t > this.now) {
        this.now = t;
        (this.listeners.tick || []).forEach((fn) => fn(t));
      }
    }
  }

  // One WebSocket per message (sensors, commands, fsw), opened by its first subscription and
  // asking the bridge for that message only (/stream?msg=); frames are {t, msg, values}.
  class Stream {
    constructor(clock, kind) {
      this.clock = clock;
      this.kind = kind;
      this.subs = new Map();
      this.connect();
    }
    connect() {
      const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
      const url = `${scheme}://${location.host}/stream?msg=${this.kind}`;
      this.ws = new WebSocket(url, 'gds');
      this.ws.onmessage = (ev) => this.frame(JSON.parse(ev.data));
      this.ws.onclose = () => setTimeout(() => this.connect(), 1000);
    }
    frame(f) {
      window.edlGds.frames += 1;
      this.clock.tick(f.t);
      for (const [key, v] of Object.entries(f.values)) {
        const fns = this.subs.get(key);
        if (fns && v !== null) {
          fns.forEach((fn) => fn({ [TIME_KEY]: f.t, value: v }));
        }
      }
    }
    subscribe(key, callback) {
      // window.edlGds counts what reached each subscriber (the plots): the Chromium test reads it
      const fn = (datum) => {
        const c = window.edlGds.delivered[key] || { n: 0, last: null };
        c.n += 1;
        c.last = datum;
        window.edlGds.delivered[key] = c;
        callback(datum);
      };
      window.edlGds.subscribed.push(key);
      if (!this.subs.has(key)) {
        this.subs.set(key, new Set());
      }
      this.subs.get(key).add(fn);
      return () => this.subs.get(key).delete(fn);
    }
  }

  function id(key) {
    return { namespace: NS, key };
  }

  function valueMetadata(f, enums) {
    const v = { key: 'value', name: f.key, unit: f.unit, hints: { range: 1 } };
    if (f.enum && enums[f.enum]) {
      v.format = 'enum';
      v.enumerations = enums[f.enum].map((s, i) => ({ value: i, string: s }));
    } else {
      v.format = INTEGER_TYPES.includes(f.type) ? 'integer' : 'float';
    }
    if (f.range) {
      v.min = f.range[0];
      v.max = f.range[1];
    }
    return v;
  }

  // The default display: a layout of overlay plots, two columns.
  function defaultDisplay(have) {
    const plots = [
      ['Altitude', ['fsw.nav_altitude_m']],
      ['Velocity', ['fsw.nav_velocity_mps']],
      ['G-load', ['fsw.nav_sensed_accel_g']],
      ['Dynamic pressure', ['trajectory.dynamic_pressure_pa']],
      ['Bank command vs bank', ['fsw.ctrl_bnkcmd_rad', 'fsw.ctrl_bnkang_rad']],
      ['Guidance phase', ['fsw.phase']]
    ].filter(([, keys]) => keys.every((k) => have.has(k)));
    const objects = {};
    const items = [];
    plots.forEach(([name, keys], i) => {
      const key = `display.plot.${i}`;
      objects[key] = {
        identifier: id(key),
        name,
        type: 'telemetry.plot.overlay',
        location: `${NS}:display`,
        composition: keys.map(id),
        configuration: { series: [], yAxis: {}, xAxis: {} }
      };
      items.push({
        type: 'subobject-view',
        id: `edl-item-${i}`,
        identifier: id(key),
        x: (i % 2) * 50,
        y: Math.floor(i / 2) * 28,
        width: 49,
        height: 27,
        hasFrame: true,
        fontSize: 'default',
        font: 'default'
      });
    });
    objects.display = {
      identifier: id('display'),
      name: 'EDL overview',
      type: 'layout',
      location: `${NS}:root`,
      composition: plots.map((_, i) => id(`display.plot.${i}`)),
      configuration: { items, layoutGrid: [10, 10], objectStyles: {} }
    };
    return objects;
  }

  function buildObjects(dict) {
    const objects = {};
    const byGroup = new Map(dict.groups.map((g) => [g.key, []]));
    const have = new Set();
    for (const f of dict.fields) {
      have.add(f.key);
      objects[f.key] = {
        identifier: id(f.key),
        name: f.key,
        type: 'edl.telemetry',
        location: `${NS}:group.${f.group}`,
        notes: f.doc,
        telemetry: {
          values: [
            { key: TIME_KEY, source: TIME_KEY, name: 'Simulated time', format: SIM_FORMAT.key,
              hints: { domain: 1 } },
            valueMetadata(f, dict.enums || {})
          ]
        }
      };
      if (!byGroup.has(f.group)) {
        byGroup.set(f.group, []);
      }
      byGroup.get(f.group).push(id(f.key));
    }
    for (const g of dict.groups) {
      objects[`group.${g.key}`] = {
        identifier: id(`group.${g.key}`),
        name: g.name,
        type: 'folder',
        location: `${NS}:root`,
        composition: byGroup.get(g.key) || []
      };
    }
    Object.assign(objects, defaultDisplay(have));
    objects.root = {
      identifier: id('root'),
      name: 'EDL-HIL',
      type: 'folder',
      location: 'ROOT',
      composition: [id('display'), ...dict.groups.map((g) => id(`group.${g.key}`))]
    };
    return objects;
  }

  function plugin(dict, clock) {
    return function install(openmct) {
      const objects = buildObjects(dict);
      const live = dict.mode !== 'replay';
      const streams = {};
      const streamOf = (key) => {
        const kind = key.startsWith('sensors.') ? 'sensors' : key.startsWith('commands.') ? 'commands' : 'fsw';
        streams[kind] = streams[kind] || new Stream(clock, kind);
        return streams[kind];
      };
      openmct.objects.addRoot(id('root'));
      // In-memory persistence: the plots keep their settings (series colours, axes) for the
      // page's life; nothing is stored on the bridge.
      openmct.objects.addProvider(NS, {
        get: (identifier) => Promise.resolve(objects[identifier.key]),
        create: (o) => {
          objects[o.identifier.key] = o;
          return Promise.resolve(true);
        },
        update: (o) => {
          objects[o.identifier.key] = o;
          return Promise.resolve(true);
        }
      });
      openmct.types.addType('edl.telemetry', {
        name: 'EDL-HIL telemetry value',
        description: 'A field of Sensors, Commands or FswTelemetry (docs/gds.md)',
        cssClass: 'icon-telemetry'
      });
      openmct.telemetry.addFormat(SIM_FORMAT);
      openmct.time.addTimeSystem({
        key: TIME_KEY,
        name: 'Simulated time',
        cssClass: 'icon-clock',
        timeFormat: SIM_FORMAT.key,
        durationFormat: SIM_FORMAT.key,
        isUTCBased: false
      });
      openmct.time.addClock(clock);
      openmct.telemetry.addProvider({
        supportsRequest: (d) => d.type === 'edl.telemetry',
        request: async (d, options) => {
          const q = new URLSearchParams({ field: d.identifier.key });
          if (Number.isFinite(options.start)) q.set('start', String(options.start));
          if (Number.isFinite(options.end)) q.set('end', String(options.end));
          const r = await fetch(`/history?${q}`);
          const body = await r.json();
          if (!r.ok) {
            throw new Error(body.error);
          }
          let samples = body.samples.filter((s) => s[1] !== null);
          if (options.strategy === 'latest' && samples.length > 0) {
            samples = samples.slice(-1);
          }
          return samples.map(([t, v]) => ({ [TIME_KEY]: t, value: v }));
        },
        supportsSubscribe: (d) => live && d.type === 'edl.telemetry',
        subscribe: (d, callback) => streamOf(d.identifier.key).subscribe(d.identifier.key, callback)
      });
    };
  }

  // Boots Open MCT for this bridge: live (the sample clock, the last two minutes) or replay
  // (fixed bounds over the whole run).
  window.edlGds = { delivered: {}, subscribed: [], frames: 0, started: false };
  window.edlGdsStart = async function (openmct) {
    const [dict, status] = await Promise.all([fetchJson('/dictionary.json'), fetchJson('/status')]);
    const clock = new SimClock();
    clock.now = status.t_last_s || 0;
    openmct.setAssetPath('/openmct');
    openmct.install(openmct.plugins.Espresso());
    openmct.install(openmct.plugins.DisplayLayout());
    openmct.install(openmct.plugins.LADTable());
    openmct.install(plugin(dict, clock));
    const fixed = { name: 'Fixed', timeSystem: TIME_KEY,
      bounds: { start: 0, end: Math.max(status.t_last_s || 0, 1) } };
    const live = { name: 'Realtime', timeSystem: TIME_KEY, clock: clock.key,
      clockOffsets: { start: -120, end: 5 } };
    openmct.install(openmct.plugins.Conductor({
      menuOptions: dict.mode === 'replay' ? [fixed, live] : [live, fixed]
    }));
    openmct.start(document.getElementById('edl-gds'));
    if (dict.mode === 'replay') {
      openmct.time.setMode('fixed', fixed.bounds);
    }
    window.edlGds.started = true;
  };
})();
