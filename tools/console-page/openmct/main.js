// The Open MCT view of the bridge: Open MCT's own plugins (layouts, plots, tables, the time
// conductor) on the ACS plugin's objects, with time following the bridge's messages, so that
// a replay's recorded times and a live bus's look alike.
/* global openmct, acsOpenMct */
const MINUTE = 60 * 1000;

openmct.setAssetPath('/vendor/openmct/');
openmct.install(openmct.plugins.LocalStorage());
openmct.install(openmct.plugins.MyItems());
openmct.install(openmct.plugins.Espresso());
openmct.install(openmct.plugins.UTCTimeSystem());
openmct.install(openmct.plugins.DisplayLayout());
openmct.install(openmct.plugins.LADTable());
openmct.install(acsOpenMct.plugin());
// The clock ticks with the newest step the bridge streams (its receipt time).
openmct.install(openmct.plugins.RemoteClock(acsOpenMct.clockIdentifier));
openmct.install(openmct.plugins.Conductor({
  menuOptions: [
    {
      name: 'Realtime',
      timeSystem: 'utc',
      clock: 'remote-clock',
      clockOffsets: { start: -2 * MINUTE, end: 5 * 1000 },
    },
    {
      name: 'Fixed',
      timeSystem: 'utc',
      bounds: { start: Date.now() - 2 * MINUTE, end: Date.now() },
    },
  ],
}));
// Open MCT starts once the dictionary is in: its objects are the dictionary's channels.
document.addEventListener('DOMContentLoaded', () => {
  acsOpenMct.ready().then(() => openmct.start(), (e) => {
    document.body.textContent = `The Open MCT view cannot start: ${e.message}`;
  });
});
