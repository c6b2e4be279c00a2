// The ACS plugin of the Open MCT view (interfaces/ICD.md, "Ground console: Open MCT"): the
// dictionary's telemetry channels as Open MCT objects (units, ranges, enumerations), live
// values from the bridge's stream (/ws) and history from its bounded history (/history),
// which under --replay holds the recording played so far.
/* exported acsOpenMct */
const acsOpenMct = (() => {
  const NAMESPACE = 'acs';
  const ROOT = { namespace: NAMESPACE, key: 'telemetry' };
  const CHANNEL_TYPE = 'acs.channel';
  const TELEMETRY_TOPIC = 'acs/telemetry';
  // The bounds of the dictionary's integer types, for Open MCT's min and max.
  const INTEGER_RANGES = { u8: 255, u16: 65535, u32: 4294967295, u64: 18446744073709551615 };
  const HISTORY_LIMIT = 10000;  // the bridge's most per answer (kMaxHistoryMessages)

  const subscribers = new Map();   // channel name -> Set of callbacks
  const delivered = new Map();     // channel name -> live values handed to Open MCT
  const latest = new Map();        // channel name -> the last of them
  const inFlight = new Map();      // /history URL -> its promise, shared by every channel
  let dictionary = null;
  let dictionaryLoaded;
  // Open MCT asks for objects as its plugins install (the clock's): they wait for this.
  const dictionaryReady = new Promise((resolve) => { dictionaryLoaded = resolve; });
  let streamNeedsToken = false;
  let token = '';

  function channelValues(channel, enumerations) {
    const time = { key: 'utc', source: 'utc', name: 'Time (bridge receipt)', format: 'utc',
      hints: { domain: 1 } };
    if (channel.type === 'vec3') {
      return [time, ...['x', 'y', 'z'].map((axis, i) => ({
        key: axis, name: `${channel.name}.${axis}`, unit: channel.unit, format: 'float',
        hints: { range: i + 1 } }))];
    }
    const value = { key: 'value', name: channel.name, unit: channel.unit, hints: { range: 1 } };
    if (channel.type in INTEGER_RANGES) {
      value.min = 0;
      value.max = INTEGER_RANGES[channel.type];
      value.format = 'integer';
    } else {
      value.format = 'float';
    }
    const named = enumerations.get(channel.enumeration);
    if (named && channel.enumeration !== 'fault_bits') {
      value.format = 'enum';
      value.enumerations = named.values.map((v) => ({ value: v.value, string: v.name }));
    }
    const values = [time, value];
    if (named && channel.enumeration === 'fault_bits') {
      // A mask: its set bits by name, beside the number.
      values.push({ key: 'names', name: `${channel.name} (${channel.enumeration})`,
        format: 'string', hints: { range: 2 } });
    }
    return values;
  }

  function channelObject(channel, enumerations) {
    return {
      identifier: { namespace: NAMESPACE, key: channel.name },
      name: channel.name,
      type: CHANNEL_TYPE,
      location: `${NAMESPACE}:${ROOT.key}`,
      notes: channel.meaning,
      telemetry: { values: channelValues(channel, enumerations) },
    };
  }

  async function loadDictionary() {
    const res = await fetch('/dictionary');
    if (!res.ok) {
      throw new Error(`GET /dictionary answered ${res.status}`);
    }
    const d = await res.json();
    const enumerations = new Map((d.enumerations || []).map((e) => [e.name, e]));
    const objects = new Map(d.telemetry.map((c) => [c.name, channelObject(c, enumerations)]));
    return { channels: d.telemetry, enumerations, objects };
  }

  // One telemetry message as the datum of one channel.
  function datumOf(channelName, message) {
    const v = message.data[channelName];
    const datum = { utc: message.t };
    if (v !== null && typeof v === 'object') {
      Object.assign(datum, { x: v.x, y: v.y, z: v.z });
    } else {
      datum.value = v;
      const bits = dictionary.enumerations.get('fault_bits');
      if (channelName === 'faults' && bits) {
        datum.names = bits.values.filter((b) => (v & b.value) !== 0).map((b) => b.name).join(' ');
      }
    }
    return datum;
  }

  function hexOf(text) {
    return [...new TextEncoder().encode(text)].map((b) => b.toString(16).padStart(2, '0')).join('');
  }

  function authHeaders() {
    return streamNeedsToken && token ? { Authorization: `Bearer ${token}` } : {};
  }

  function onBatch(batch) {
    if (batch.type !== 'batch' || batch.history) {
      return;  // the history comes from /history, asked for by the views that need it
    }
    for (const m of batch.messages) {
      if (m.topic !== TELEMETRY_TOPIC) {
        continue;
      }
      for (const [name, callbacks] of subscribers) {
        if (callbacks.size > 0) {
          const datum = datumOf(name, m);
          callbacks.forEach((cb) => cb(datum));
          delivered.set(name, (delivered.get(name) || 0) + 1);
          latest.set(name, datum);
        }
      }
    }
  }

  // The stream, reopened a second after it closes (a restarted bridge, a lost network).
  function connect() {
    const ws = new WebSocket(`ws://${location.host}/ws`,
      streamNeedsToken ? [`acs-token.${hexOf(token)}`] : []);
    ws.onmessage = (e) => onBatch(JSON.parse(e.data));
    ws.onclose = () => { setTimeout(connect, 1000); };
  }

  function historyUrl(options) {
    const q = new URLSearchParams({ topic: TELEMETRY_TOPIC });
    if (Number.isFinite(options.start)) {
      q.set('start', String(options.start));
    }
    if (Number.isFinite(options.end)) {
      q.set('end', String(options.end));
    }
    const latest = options.strategy === 'latest';
    q.set('limit', String(latest ? Math.min(Math.max(1, options.size || 1), HISTORY_LIMIT)
      : HISTORY_LIMIT));
    return `/history?${q}`;
  }

  // One request per window, whichever channels ask for it at once.
  function historyOf(url) {
    if (!inFlight.has(url)) {
      const p = fetch(url, { headers: authHeaders() }).then(async (res) => {
        const body = await res.json();
        if (!res.ok) {
          throw new Error(`GET ${url} answered ${res.status}: ${body.error}`);
        }
        return body;
      }).finally(() => inFlight.delete(url));
      inFlight.set(url, p);
    }
    return inFlight.get(url);
  }

  const objectProvider = {
    get: async (identifier) => {
      await dictionaryReady;
      if (identifier.key === ROOT.key) {
        return { identifier, name: 'ACS telemetry', type: 'folder', location: 'ROOT' };
      }
      const o = dictionary.objects.get(identifier.key);
      if (!o) {
        throw new Error(`no telemetry channel ${identifier.key} in the dictionary`);
      }
      return o;
    },
  };

  const compositionProvider = {
    appliesTo: (o) => o.identifier.namespace === NAMESPACE && o.identifier.key === ROOT.key,
    load: async () => (await dictionaryReady).channels.map((c) => ({ namespace: NAMESPACE, key: c.name })),
  };

  const telemetryProvider = {
    supportsRequest: (o) => o.type === CHANNEL_TYPE,
    request: async (o, options) => {
      const answer = await historyOf(historyUrl(options));
      return answer.messages.map((m) => datumOf(o.identifier.key, m));
    },
    supportsSubscribe: (o) => o.type === CHANNEL_TYPE,
    subscribe: (o, callback) => {
      const name = o.identifier.key;
      if (!subscribers.has(name)) {
        subscribers.set(name, new Set());
      }
      subscribers.get(name).add(callback);
      return () => subscribers.get(name).delete(callback);
    },
  };

  function plugin() {
    return (mct) => {
      mct.types.addType(CHANNEL_TYPE, {
        name: 'ACS telemetry channel',
        description: 'A channel of the FSW telemetry, as the flight code\'s dictionary declares it',
        cssClass: 'icon-telemetry',
      });
      mct.objects.addRoot(ROOT);
      mct.objects.addProvider(NAMESPACE, objectProvider);
      mct.composition.addProvider(compositionProvider);
      mct.telemetry.addProvider(telemetryProvider);
    };
  }

  // Before Open MCT starts: the dictionary (the objects), and whether the stream needs the
  // token (off loopback), asked of the operator once per tab.
  async function ready() {
    const status = await (await fetch('/status')).json();
    streamNeedsToken = status.stream_token_required === true;
    if (streamNeedsToken) {
      token = sessionStorage.getItem('acs-token')
        || window.prompt('This bridge\'s token (the stream and its history need it):') || '';
      sessionStorage.setItem('acs-token', token);
    }
    dictionary = await loadDictionary();
    dictionaryLoaded(dictionary);
    connect();
  }

  return {
    plugin,
    ready,
    clockIdentifier: { namespace: NAMESPACE, key: 'step' },
    delivered,
    latest,
  };
})();
