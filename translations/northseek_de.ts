<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>MainWindow</name>
    <message>
        <source>NorthSeek: run finished</source>
        <translation>NorthSeek: Lauf beendet</translation>
    </message>
    <message>
        <source>NorthSeek: run ended: %1</source>
        <translation>NorthSeek: Lauf endete: %1</translation>
    </message>
    <message>
        <source>NorthSeek</source>
        <translation>NorthSeek</translation>
    </message>
    <message>
        <source>Raw rate</source>
        <translation>Rohdrehrate</translation>
    </message>
    <message>
        <source>Filtered rate</source>
        <translation>Gefilterte Drehrate</translation>
    </message>
    <message>
        <source>Table angle</source>
        <translation>Drehtischwinkel</translation>
    </message>
    <message>
        <source>Phases</source>
        <translation>Phasen</translation>
    </message>
    <message>
        <source>Follow</source>
        <translation>Mitführen</translation>
    </message>
    <message>
        <source>Show the whole run as it grows (wheel zoom or drag stops following)</source>
        <translation>Den ganzen Lauf zeigen, während er wächst (Zoomen mit dem Mausrad oder Ziehen beendet das Mitführen)</translation>
    </message>
    <message>
        <source>Wheel: zoom time · drag: pan · double-click: all</source>
        <translation>Mausrad: Zeit zoomen · Ziehen: verschieben · Doppelklick: alles</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>Kurs</translation>
    </message>
    <message>
        <source>Heading convergence</source>
        <translation>Kurskonvergenz</translation>
    </message>
    <message>
        <source>Rate vs table angle</source>
        <translation>Drehrate über Tischwinkel</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Allan-Abweichung</translation>
    </message>
    <message>
        <source>Gyro time</source>
        <translation>Gyro-Zeit</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <source>Event log</source>
        <translation>Ereignisprotokoll</translation>
    </message>
    <message>
        <source>Operator notes: saved in the session (session.json) when the run ends.</source>
        <translation>Notizen des Bedieners: werden am Ende des Laufs in der Sitzung gespeichert (session.json).</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>Sitzung ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>Sitzungsordner öffnen</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>Sitzung öffnen</translation>
    </message>
    <message>
        <source>Replay a recorded session into the plots</source>
        <translation>Eine aufgezeichnete Sitzung in die Diagramme abspielen</translation>
    </message>
    <message>
        <source>Open gyro &amp;log (CSV)…</source>
        <translation>Gyro-&amp;Log öffnen (CSV)…</translation>
    </message>
    <message>
        <source>Open gyro log</source>
        <translation>Gyro-Log öffnen</translation>
    </message>
    <message>
        <source>Gyro logs (*.csv)</source>
        <translation>Gyro-Logs (*.csv)</translation>
    </message>
    <message>
        <source>&amp;Recent sessions</source>
        <translation>&amp;Letzte Sitzungen</translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation>Bericht &amp;exportieren…</translation>
    </message>
    <message>
        <source>Save &amp;screenshot…</source>
        <translation>&amp;Bildschirmfoto speichern…</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>Bildschirmfoto speichern</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Could not write %1.</source>
        <translation>%1 konnte nicht geschrieben werden.</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Run</source>
        <translation>&amp;Lauf</translation>
    </message>
    <message>
        <source>&amp;Start</source>
        <translation>&amp;Starten</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Starten</translation>
    </message>
    <message>
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <source>&amp;Resume</source>
        <translation>&amp;Fortsetzen</translation>
    </message>
    <message>
        <source>&amp;Abort</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>&amp;Auswertung</translation>
    </message>
    <message>
        <source>N-position &amp;fit</source>
        <translation>N-Positionen-&amp;Fit</translation>
    </message>
    <message>
        <source>F&amp;our-position</source>
        <translation>&amp;Vier-Positionen</translation>
    </message>
    <message>
        <source>&amp;Two-position (paper)</source>
        <translation>&amp;Zwei-Positionen (Artikel)</translation>
    </message>
    <message>
        <source>&amp;Continuous rotation</source>
        <translation>&amp;Kontinuierliche Drehung</translation>
    </message>
    <message>
        <source>Re-analyze: %1</source>
        <translation>Neu auswerten: %1</translation>
    </message>
    <message>
        <source>Show raw points in rate vs angle</source>
        <translation>Rohpunkte in Drehrate über Winkel zeigen</translation>
    </message>
    <message>
        <source>Allan confidence as bars</source>
        <translation>Allan-Konfidenz als Fehlerbalken</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Show the &amp;Allan view</source>
        <translation>&amp;Allan-Ansicht zeigen</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <source>&amp;Theme</source>
        <translation>&amp;Farbschema</translation>
    </message>
    <message>
        <source>Follow the system</source>
        <translation>Wie das System</translation>
    </message>
    <message>
        <source>Light</source>
        <translation>Hell</translation>
    </message>
    <message>
        <source>Dark</source>
        <translation>Dunkel</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About NorthSeek</source>
        <translation>&amp;Über NorthSeek</translation>
    </message>
    <message>
        <source>About NorthSeek</source>
        <translation>Über NorthSeek</translation>
    </message>
    <message>
        <source>%1
North finding with a MEMS gyroscope on a turntable.</source>
        <translation>%1
Nordsuche mit einem MEMS-Gyroskop auf einem Drehtisch.</translation>
    </message>
    <message>
        <source>A run is already going.</source>
        <translation>Es läuft bereits ein Lauf.</translation>
    </message>
    <message>
        <source>Plan: %1</source>
        <translation>Plan: %1</translation>
    </message>
    <message>
        <source>Cannot create the session folder %1.</source>
        <translation>Der Sitzungsordner %1 kann nicht angelegt werden.</translation>
    </message>
    <message>
        <source>The run could not start.</source>
        <translation>Der Lauf konnte nicht starten.</translation>
    </message>
    <message>
        <source>NorthSeek — %1%2</source>
        <translation>NorthSeek — %1%2</translation>
    </message>
    <message>
        <source> (simulated bench)</source>
        <translation> (simulierter Prüfstand)</translation>
    </message>
    <message>
        <source>Recording into %1</source>
        <translation>Aufzeichnung nach %1</translation>
    </message>
    <message>
        <source>Abort the run</source>
        <translation>Lauf abbrechen</translation>
    </message>
    <message>
        <source>Abort the run? What was recorded so far stays in the session.</source>
        <translation>Den Lauf abbrechen? Was bisher aufgezeichnet wurde, bleibt in der Sitzung.</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>vom Bediener abgebrochen</translation>
    </message>
    <message>
        <source>Finish or abort the run before opening a session.</source>
        <translation>Beenden oder brechen Sie den Lauf ab, bevor Sie eine Sitzung öffnen.</translation>
    </message>
    <message>
        <source>Cannot open %1.</source>
        <translation>%1 kann nicht geöffnet werden.</translation>
    </message>
    <message>
        <source>NorthSeek — %1 (replay)</source>
        <translation>NorthSeek — %1 (Wiedergabe)</translation>
    </message>
    <message>
        <source>Replaying %1 (%2 samples)</source>
        <translation>Wiedergabe von %1 (%2 Abtastwerte)</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>dropped %1</source>
        <translation>verloren %1</translation>
    </message>
    <message>
        <source>position %1/%2</source>
        <translation>Position %1/%2</translation>
    </message>
    <message>
        <source>position –</source>
        <translation>Position –</translation>
    </message>
    <message>
        <source>elapsed %1 · remaining %2</source>
        <translation>vergangen %1 · verbleibend %2</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>bereit</translation>
    </message>
    <message>
        <source>replaying</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>Zustand: %1</translation>
    </message>
    <message>
        <source>elapsed – · remaining –</source>
        <translation>vergangen – · verbleibend –</translation>
    </message>
    <message>
        <source>– Hz</source>
        <translation>– Hz</translation>
    </message>
    <message>
        <source>dropped 0</source>
        <translation>verloren 0</translation>
    </message>
    <message>
        <source>heading %1° ± %2° (1σ)</source>
        <translation>Kurs %1° ± %2° (1σ)</translation>
    </message>
    <message>
        <source>no heading</source>
        <translation>kein Kurs</translation>
    </message>
    <message>
        <source>Finished: %1 — %2%3</source>
        <translation>Beendet: %1 — %2%3</translation>
    </message>
    <message>
        <source>Finished: %1</source>
        <translation>Beendet: %1</translation>
    </message>
    <message>
        <source>This build has no report writer.</source>
        <translation>Diese Version enthält keinen Berichtsgenerator.</translation>
    </message>
    <message>
        <source>Nothing to analyze: run a plan or open a session first.</source>
        <translation>Nichts auszuwerten: zuerst einen Plan ausführen oder eine Sitzung öffnen.</translation>
    </message>
    <message>
        <source>Re-analysis (%1) failed: %2</source>
        <translation>Neuauswertung (%1) fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>Re-analysis (%1, latitude %2°): heading %3° ± %4° (1σ)</source>
        <translation>Neuauswertung (%1, Breite %2°): Kurs %3° ± %4° (1σ)</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>Bericht exportieren</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>Bericht geschrieben nach %1</translation>
    </message>
    <message>
        <source>Quit</source>
        <translation>Beenden</translation>
    </message>
    <message>
        <source>A run is going. Abort it and quit? The data so far is kept.</source>
        <translation>Ein Lauf ist aktiv. Abbrechen und beenden? Die bisherigen Daten bleiben erhalten.</translation>
    </message>
    <message>
        <source>window closed</source>
        <translation>Fenster geschlossen</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbinde</translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation>Aufwärmen</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>Beruhigung</translation>
    </message>
    <message>
        <source>dwelling</source>
        <translation>Messung</translation>
    </message>
    <message>
        <source>computing</source>
        <translation>Berechnung</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>pausiert</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>done (replay)</source>
        <translation>fertig (Wiedergabe)</translation>
    </message>
    <message>
        <source>Notes saved in the session.</source>
        <translation>Notizen in der Sitzung gespeichert.</translation>
    </message>
    <message>
        <source>Notes not saved: %1</source>
        <translation>Notizen nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>⚠ Affects the result: %1</source>
        <translation>⚠ Beeinflusst das Ergebnis: %1</translation>
    </message>
    <message>
        <source>see the warning above the plot</source>
        <translation>siehe Warnung oben</translation>
    </message>
    <message>
        <source>The notes could not be saved (%1). Quit and lose them?</source>
        <translation>Die Notizen konnten nicht gespeichert werden (%1). Beenden und sie verwerfen?</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>Every panel back in its place, the window fitted to the screen</source>
        <translation>Alle Bereiche an ihren Platz, das Fenster passend zum Bildschirm</translation>
    </message>
    <message>
        <source>no session is open to keep them</source>
        <translation>keine Sitzung geöffnet, die sie aufnehmen könnte</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>%1 ist nicht lesbar</translation>
    </message>
    <message>
        <source>%1 is not a session file</source>
        <translation>%1 ist keine Sitzungsdatei</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>state</source>
        <comment>event kind</comment>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>move</source>
        <comment>event kind</comment>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>position</source>
        <comment>event kind</comment>
        <translation>Position</translation>
    </message>
    <message>
        <source>fault</source>
        <comment>event kind</comment>
        <translation>Störung</translation>
    </message>
    <message>
        <source>recovery</source>
        <comment>event kind</comment>
        <translation>Wiederherstellung</translation>
    </message>
    <message>
        <source>estimate</source>
        <comment>event kind</comment>
        <translation>Schätzung</translation>
    </message>
    <message>
        <source>info</source>
        <comment>event kind</comment>
        <translation>Info</translation>
    </message>
    <message>
        <source>error</source>
        <comment>event kind</comment>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Static run: no heading</source>
        <translation>Statischer Lauf: kein Kurs</translation>
    </message>
    <message>
        <source>No heading: %1</source>
        <translation>Kein Kurs: %1</translation>
    </message>
    <message>
        <source>No heading</source>
        <translation>Kein Kurs</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>Drehtisch</translation>
    </message>
    <message>
        <source>Turntable console</source>
        <translation>Drehtisch-Konsole</translation>
    </message>
    <message>
        <source>Gyro console</source>
        <translation>Gyro-Konsole</translation>
    </message>
    <message>
        <source>Manual control</source>
        <translation>Handsteuerung</translation>
    </message>
    <message>
        <source>manual turntable: %1</source>
        <translation>Drehtisch von Hand: %1</translation>
    </message>
    <message>
        <source>console %1 %2 %3</source>
        <translation>Konsole %1 %2 %3</translation>
    </message>
    <message>
        <source>A run holds the devices&apos; ports until it ends.</source>
        <translation>Ein Lauf belegt die Anschlüsse der Geräte, bis er endet.</translation>
    </message>
    <message>
        <source>(more lines before the run are in the window&apos;s event log only)</source>
        <translation>(weitere Zeilen vor dem Lauf stehen nur im Ereignisprotokoll des Fensters)</translation>
    </message>
    <message>
        <source>before the run: %1</source>
        <translation>vor dem Lauf: %1</translation>
    </message>
    <message>
        <source>Session &amp;browser…</source>
        <translation>Sitzungs&amp;übersicht…</translation>
    </message>
    <message>
        <source>Save noise model as &amp;sensor file…</source>
        <translation>Rauschmodell als &amp;Sensordatei speichern…</translation>
    </message>
    <message>
        <source>Save sensor file</source>
        <translation>Sensordatei speichern</translation>
    </message>
    <message>
        <source>Sensor files (*.json)</source>
        <translation>Sensordateien (*.json)</translation>
    </message>
    <message>
        <source>&amp;Manual</source>
        <translation>&amp;Handbuch</translation>
    </message>
    <message>
        <source>this run has no fitted noise model yet</source>
        <translation>dieser Lauf hat noch kein angepasstes Rauschmodell</translation>
    </message>
    <message>
        <source>this run</source>
        <translation>diesem Lauf</translation>
    </message>
    <message>
        <source>Noise model fitted to the Allan deviation of %1%2</source>
        <translation>An die Allan-Abweichung von %1 angepasstes Rauschmodell%2</translation>
    </message>
    <message>
        <source> (not resolved, 0 here: %1)</source>
        <translation> (nicht aufgelöst, hier 0: %1)</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>%1 was written but does not load: %2</source>
        <translation>%1 wurde geschrieben, lässt sich aber nicht laden: %2</translation>
    </message>
    <message>
        <source>Sensor file %1 saved and chosen for the gyro.</source>
        <translation>Sensordatei %1 gespeichert und für das Gyro gewählt.</translation>
    </message>
    <message>
        <source>%1 %2 %3 (not resolved: upper limit)</source>
        <translation>%1 %2 %3 (nicht aufgelöst: Obergrenze)</translation>
    </message>
</context>
<context>
    <name>ManualViewer</name>
    <message>
        <source>NorthSeek manual</source>
        <translation>NorthSeek-Handbuch</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
</context>
<context>
    <name>Report</name>
    <message>
        <source>Session &lt;b&gt;%1&lt;/b&gt; &amp;#160;·&amp;#160; %2 &amp;#160;·&amp;#160; report generated %3</source>
        <translation>Sitzung &lt;b&gt;%1&lt;/b&gt; &amp;#160;·&amp;#160; %2 &amp;#160;·&amp;#160; Bericht erstellt %3</translation>
    </message>
    <message>
        <source>date not recorded</source>
        <translation>Datum nicht aufgezeichnet</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>Diagramme</translation>
    </message>
    <message>
        <source>Operator notes</source>
        <translation>Notizen des Bedieners</translation>
    </message>
    <message>
        <source>none</source>
        <comment>operator notes</comment>
        <translation>keine</translation>
    </message>
    <message>
        <source>Notes on this report</source>
        <translation>Hinweise zu diesem Bericht</translation>
    </message>
    <message>
        <source>NorthSeek · %1 · session %2</source>
        <translation>NorthSeek · %1 · Sitzung %2</translation>
    </message>
    <message>
        <source>page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>quantization</source>
        <translation>Quantisierung</translation>
    </message>
    <message>
        <source>angle random walk</source>
        <translation>Winkel-Random-Walk</translation>
    </message>
    <message>
        <source>bias instability</source>
        <translation>Bias-Instabilität</translation>
    </message>
    <message>
        <source>rate random walk</source>
        <translation>Drehraten-Random-Walk</translation>
    </message>
    <message>
        <source>rate ramp</source>
        <translation>Drehratenrampe</translation>
    </message>
    <message>
        <source>%1 %2 %3 (not resolved: upper limit)</source>
        <translation>%1 %2 %3 (nicht aufgelöst: Obergrenze)</translation>
    </message>
    <message>
        <source>recomputed</source>
        <translation>neu berechnet</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>ARW %1&amp;#160;&amp;#160; bias instability %2</source>
        <translation>ARW %1&amp;#160;&amp;#160; Bias-Instabilität %2</translation>
    </message>
    <message>
        <source>Static recording: this report is the noise characterization of the gyro (Allan deviation and IEEE Std 952 noise terms below). No heading is computed.</source>
        <translation>Statische Aufzeichnung: Dieser Bericht ist die Rauschcharakterisierung des Gyroskops (Allan-Abweichung und Rauschterme nach IEEE Std 952 unten). Es wird kein Kurs berechnet.</translation>
    </message>
    <message>
        <source>No noise model: %1</source>
        <translation>Kein Rauschmodell: %1</translation>
    </message>
    <message>
        <source>No heading</source>
        <translation>Kein Kurs</translation>
    </message>
    <message>
        <source>method: %1</source>
        <translation>Verfahren: %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>keines</translation>
    </message>
    <message>
        <source>Heading %1°</source>
        <translation>Kurs %1°</translation>
    </message>
    <message>
        <source>± %1° (1σ)</source>
        <translation>± %1° (1σ)</translation>
    </message>
    <message>
        <source>95 % interval %1°</source>
        <translation>95-%-Intervall %1°</translation>
    </message>
    <message>
        <source>Heading: azimuth of the gyro&apos;s sensitive axis at table angle 0, clockwise from true north (METHOD.md §1). σ is the estimator&apos;s 1-sigma; the interval is the 95 % interval.</source>
        <translation>Kurs: Azimut der empfindlichen Achse des Gyroskops bei Tischwinkel 0, im Uhrzeigersinn von geografisch Nord (METHOD.md §1). σ ist die 1-Sigma-Unsicherheit des Schätzers; das Intervall ist das 95-%-Intervall.</translation>
    </message>
    <message>
        <source>All methods on the same data</source>
        <translation>Alle Verfahren auf denselben Daten</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <source>Heading (deg)</source>
        <translation>Kurs (°)</translation>
    </message>
    <message>
        <source>σ (deg)</source>
        <translation>σ (°)</translation>
    </message>
    <message>
        <source>95 % interval (deg)</source>
        <translation>95-%-Intervall (°)</translation>
    </message>
    <message>
        <source>Amplitude (deg/h)</source>
        <translation>Amplitude (°/h)</translation>
    </message>
    <message>
        <source>Implied latitude (deg)</source>
        <translation>Abgeleitete Breite (°)</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Quelle</translation>
    </message>
    <message>
        <source>not available: %1</source>
        <translation>nicht verfügbar: %1</translation>
    </message>
    <message>
        <source>not recorded</source>
        <translation>nicht aufgezeichnet</translation>
    </message>
    <message>
        <source>Setup</source>
        <translation>Aufbau</translation>
    </message>
    <message>
        <source>Latitude</source>
        <translation>Geografische Breite</translation>
    </message>
    <message>
        <source>%1° N</source>
        <translation>%1° N</translation>
    </message>
    <message>
        <source>%1° S</source>
        <translation>%1° S</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>Geräte</translation>
    </message>
    <message>
        <source>identity %1</source>
        <translation>Kennung %1</translation>
    </message>
    <message>
        <source>protocol %1</source>
        <translation>Protokoll %1</translation>
    </message>
    <message>
        <source>port %1</source>
        <translation>Anschluss %1</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Simulated heading</source>
        <translation>Simulierter Kurs</translation>
    </message>
    <message>
        <source>%1° (the truth of this simulated run)</source>
        <translation>%1° (der wahre Wert dieses simulierten Laufs)</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>Sample rate</source>
        <translation>Abtastrate</translation>
    </message>
    <message>
        <source>%1 Hz (%2 samples)</source>
        <translation>%1 Hz (%2 Messwerte)</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>End</source>
        <translation>Ende</translation>
    </message>
    <message>
        <source>Recorded with</source>
        <translation>Aufgezeichnet mit</translation>
    </message>
    <message>
        <source>Report made with</source>
        <translation>Bericht erstellt mit</translation>
    </message>
    <message>
        <source>Diagnostics</source>
        <translation>Diagnose</translation>
    </message>
    <message>
        <source>Fitted amplitude %1%2 deg/h; expected Earth rate at %3° latitude ω&lt;sub&gt;e&lt;/sub&gt; cos φ = %4 deg/h (ratio %5).</source>
        <translation>Angepasste Amplitude %1%2 °/h; erwartete Erddrehrate bei %3° Breite ω&lt;sub&gt;e&lt;/sub&gt; cos φ = %4 °/h (Verhältnis %5).</translation>
    </message>
    <message>
        <source>Latitude implied by the amplitude: %1° (recorded %2°).</source>
        <translation>Aus der Amplitude abgeleitete Breite: %1° (aufgezeichnet %2°).</translation>
    </message>
    <message>
        <source>The amplitude exceeds the Earth rate: no latitude is implied (check the scale factor).</source>
        <translation>Die Amplitude übersteigt die Erddrehrate: Es ergibt sich keine Breite (Skalenfaktor prüfen).</translation>
    </message>
    <message>
        <source>Simulated run: the heading error is %1° = %2 σ.</source>
        <translation>Simulierter Lauf: Der Kursfehler beträgt %1° = %2 σ.</translation>
    </message>
    <message>
        <source>Fitted bias %1 deg/h.</source>
        <translation>Angepasster Bias %1 °/h.</translation>
    </message>
    <message>
        <source>Per-position means (%1)</source>
        <translation>Mittelwerte je Position (%1)</translation>
    </message>
    <message>
        <source>Table angle (deg)</source>
        <translation>Tischwinkel (°)</translation>
    </message>
    <message>
        <source>Mean rate (deg/h)</source>
        <translation>Mittlere Drehrate (°/h)</translation>
    </message>
    <message>
        <source>Std. error (deg/h)</source>
        <translation>Standardfehler (°/h)</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <source>Residual (deg/h)</source>
        <translation>Residuum (°/h)</translation>
    </message>
    <message>
        <source>Allan noise terms</source>
        <translation>Allan-Rauschterme</translation>
    </message>
    <message>
        <source>No Allan noise model: %1</source>
        <translation>Kein Allan-Rauschmodell: %1</translation>
    </message>
    <message>
        <source>Term (IEEE Std 952)</source>
        <translation>Term (IEEE Std 952)</translation>
    </message>
    <message>
        <source>Value (1σ)</source>
        <translation>Wert (1σ)</translation>
    </message>
    <message>
        <source>, fit good</source>
        <translation>, Anpassung gut</translation>
    </message>
    <message>
        <source>, fit widened</source>
        <translation>, Anpassung aufgeweitet</translation>
    </message>
    <message>
        <source> (every σ widened by %1)</source>
        <translation> (jedes σ um den Faktor %1 aufgeweitet)</translation>
    </message>
    <message>
        <source>Whole-curve weighted fit of AVAR(τ) = Σ C&lt;sub&gt;n&lt;/sub&gt; τ&lt;sup&gt;n&lt;/sup&gt; to the %1 curve (%2 samples); χ²/dof = %3%4.%5</source>
        <translation>Gewichtete Anpassung von AVAR(τ) = Σ C&lt;sub&gt;n&lt;/sub&gt; τ&lt;sup&gt;n&lt;/sup&gt; an die gesamte %1-Kurve (%2 Messwerte); χ²/FG = %3%4.%5</translation>
    </message>
    <message>
        <source>Faults and recoveries</source>
        <translation>Störungen und Wiederherstellungen</translation>
    </message>
    <message>
        <source>No faults were logged (%1 events in events.csv).</source>
        <translation>Es wurden keine Störungen protokolliert (%1 Ereignisse in events.csv).</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Wall clock</source>
        <translation>Uhrzeit</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>What happened</source>
        <translation>Was geschah</translation>
    </message>
    <message>
        <source>position %1: %2</source>
        <translation>Position %1: %2</translation>
    </message>
    <message>
        <source>%1 events in events.csv in all.</source>
        <translation>Insgesamt %1 Ereignisse in events.csv.</translation>
    </message>
    <message>
        <source>%1, %2 UTC</source>
        <comment>date, time</comment>
        <translation>%1, %2 UTC</translation>
    </message>
    <message>
        <source>fit</source>
        <comment>method</comment>
        <translation>Ausgleich</translation>
    </message>
    <message>
        <source>four-position</source>
        <comment>method</comment>
        <translation>Vier-Positionen</translation>
    </message>
    <message>
        <source>two-position</source>
        <comment>method</comment>
        <translation>Zwei-Positionen</translation>
    </message>
    <message>
        <source>Kalman</source>
        <comment>method</comment>
        <translation>Kalman</translation>
    </message>
    <message>
        <source>continuous</source>
        <comment>method</comment>
        <translation>kontinuierlich</translation>
    </message>
    <message>
        <source>fit (N-position least squares)</source>
        <translation>Ausgleich (N Positionen, kleinste Quadrate)</translation>
    </message>
    <message>
        <source>four-position (atan2)</source>
        <translation>Vier-Positionen (atan2)</translation>
    </message>
    <message>
        <source>two-position (arccos, paper eq. 9)</source>
        <translation>Zwei-Positionen (arccos, Artikel Gl. 9)</translation>
    </message>
    <message>
        <source>Kalman (state-space)</source>
        <translation>Kalman (Zustandsraum)</translation>
    </message>
    <message>
        <source>continuous rotation</source>
        <translation>kontinuierliche Drehung</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>%1 h</source>
        <translation>%1 h</translation>
    </message>
    <message>
        <source>Simulated bench</source>
        <translation>Simulierter Prüfstand</translation>
    </message>
    <message>
        <source>Rate versus time</source>
        <translation>Drehrate über der Zeit</translation>
    </message>
    <message>
        <source>Raw gyro rate and the rate after the paper&apos;s filter (%1)%2.</source>
        <translation>Rohe Gyro-Drehrate und die Drehrate nach dem Filter des Artikels (%1)%2.</translation>
    </message>
    <message>
        <source>none</source>
        <comment>filter</comment>
        <translation>keiner</translation>
    </message>
    <message>
        <source>; table angle on the right axis, move / settle / dwell phases shaded</source>
        <translation>; Tischwinkel auf der rechten Achse, Phasen Bewegung / Beruhigung / Messung schattiert</translation>
    </message>
    <message>
        <source>Rate versus table angle</source>
        <translation>Drehrate über dem Tischwinkel</translation>
    </message>
    <message>
        <source>Per-position means (95 % error bars) against the fitted sinusoid w = A cos(ψ + θ) + b of the %1 method; residuals below.</source>
        <translation>Mittelwerte je Position (95-%-Fehlerbalken) gegen die angepasste Sinuskurve w = A cos(ψ + θ) + b des Verfahrens %1; Residuen darunter.</translation>
    </message>
    <message>
        <source>Allan deviation</source>
        <translation>Allan-Abweichung</translation>
    </message>
    <message>
        <source>%1%2 with its %3 % confidence interval%4.</source>
        <translation>%1%2 mit ihrem %3-%-Konfidenzintervall%4.</translation>
    </message>
    <message>
        <source> of the rate less the fitted Earth-rate model</source>
        <translation> der Drehrate abzüglich des angepassten Erddrehratenmodells</translation>
    </message>
    <message>
        <source>, the fitted noise model and its terms</source>
        <translation>, das angepasste Rauschmodell und seine Terme</translation>
    </message>
    <message>
        <source> (no noise model could be fitted)</source>
        <translation> (kein Rauschmodell anpassbar)</translation>
    </message>
    <message>
        <source>Heading convergence</source>
        <translation>Kurskonvergenz</translation>
    </message>
    <message>
        <source>Heading ± 1σ from the positions so far (fit), and σ against the planner&apos;s prediction for this plan%1.</source>
        <translation>Kurs ± 1σ aus den bisherigen Positionen (Ausgleichsrechnung) und σ gegen die Vorhersage des Planers für diesen Plan%1.</translation>
    </message>
    <message>
        <source> (no noise model for a prediction)</source>
        <translation> (kein Rauschmodell für eine Vorhersage)</translation>
    </message>
    <message>
        <source>positions %1 deg</source>
        <translation>Positionen %1°</translation>
    </message>
    <message>
        <source>%1 positions</source>
        <translation>%1 Positionen</translation>
    </message>
    <message>
        <source>dwell %1 s</source>
        <translation>Messphase %1 s</translation>
    </message>
    <message>
        <source>settle %1 s</source>
        <translation>Beruhigung %1 s</translation>
    </message>
    <message>
        <source>%1 sweep(s)</source>
        <translation>%1 Durchgang/Durchgänge</translation>
    </message>
    <message>
        <source>order forward</source>
        <translation>Reihenfolge vorwärts</translation>
    </message>
    <message>
        <source>order forward then back</source>
        <translation>Reihenfolge hin und zurück</translation>
    </message>
    <message>
        <source>order %1</source>
        <translation>Reihenfolge %1</translation>
    </message>
    <message>
        <source>rotation %1 deg/s</source>
        <translation>Drehung %1 °/s</translation>
    </message>
    <message>
        <source>%1 revolutions</source>
        <translation>%1 Umdrehungen</translation>
    </message>
    <message>
        <source>duration %1 s</source>
        <translation>Dauer %1 s</translation>
    </message>
    <message>
        <source>warm-up %1 s</source>
        <translation>Aufwärmen %1 s</translation>
    </message>
    <message>
        <source>North-finding report</source>
        <translation>Nordsuche-Bericht</translation>
    </message>
    <message>
        <source>Gyro noise characterization</source>
        <translation>Rauschcharakterisierung des Gyroskops</translation>
    </message>
    <message>
        <source>paper filter (eq. 3-6)</source>
        <translation>Filter des Artikels (Gl. 3–6)</translation>
    </message>
    <message>
        <source>The session has no events.csv.</source>
        <translation>Die Sitzung hat keine events.csv.</translation>
    </message>
    <message>
        <source>The event log could not be read: %1</source>
        <translation>Das Ereignisprotokoll konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>A damaged event log row was left out: %1</source>
        <translation>Eine beschädigte Zeile des Ereignisprotokolls wurde ausgelassen: %1</translation>
    </message>
    <message>
        <source>The samples could not be read: %1</source>
        <translation>Die Messwerte konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>A damaged sample row was left out: %1</source>
        <translation>Eine beschädigte Messwertzeile wurde ausgelassen: %1</translation>
    </message>
    <message>
        <source>The samples could not be re-analysed: %1</source>
        <translation>Die Messwerte konnten nicht neu ausgewertet werden: %1</translation>
    </message>
    <message>
        <source>Re-analysis of samples.csv with %1 gives %2° ± %3°, the session recorded %4° ± %5°.</source>
        <translation>Die Neuauswertung von samples.csv mit %1 ergibt %2° ± %3°, die Sitzung zeichnete %4° ± %5° auf.</translation>
    </message>
    <message>
        <source>session.json still says &quot;running&quot;: the recording did not close (crash or still in progress); the report shows what is there.</source>
        <translation>session.json meldet noch „running“: Die Aufzeichnung wurde nicht abgeschlossen (Absturz oder noch im Gang); der Bericht zeigt, was vorhanden ist.</translation>
    </message>
    <message>
        <source>Residual of the rotation samples about the fitted Earth-rate model (bias + c cos θ − s sin θ + drift).</source>
        <translation>Residuum der Drehungs-Messwerte gegenüber dem angepassten Erddrehratenmodell (Bias + c cos θ − s sin θ + Drift).</translation>
    </message>
    <message>
        <source>Residual of the dwell samples about the fitted Earth-rate model (bias + c cos θ − s sin θ and its drift terms), %1 dwells in time order with moves and settling left out: unlike removing each dwell&apos;s mean, this keeps the bias instability in the curve.</source>
        <translation>Residuum der Messphasen-Werte gegenüber dem angepassten Erddrehratenmodell (Bias + c cos θ − s sin θ und seine Driftterme), %1 Messphasen in zeitlicher Reihenfolge, Bewegung und Beruhigung ausgelassen: Anders als das Abziehen des Mittelwerts jeder Messphase bleibt so die Bias-Instabilität in der Kurve.</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>Ausgleich</translation>
    </message>
    <message>
        <source>four-position</source>
        <translation>Vier-Positionen</translation>
    </message>
    <message>
        <source>two-position</source>
        <translation>Zwei-Positionen</translation>
    </message>
    <message>
        <source>kalman</source>
        <translation>Kalman</translation>
    </message>
    <message>
        <source>continuous</source>
        <translation>kontinuierlich</translation>
    </message>
    <message>
        <source>Gyro axes fused into one heading: %1.</source>
        <translation>Zu einem Kurs vereinte Gyro-Achsen: %1.</translation>
    </message>
    <message>
        <source>Table tilt %1 ± %2° toward azimuth %3 ± %4°</source>
        <translation>Tischneigung %1 ± %2° in Richtung Azimut %3 ± %4°</translation>
    </message>
    <message>
        <source>Table tilt %1 ± %2° (within its noise: no direction)</source>
        <translation>Tischneigung %1 ± %2° (innerhalb ihres Rauschens: keine Richtung)</translation>
    </message>
    <message>
        <source>levelled: the heading is corrected by %1 ± %2°.</source>
        <translation>nivelliert: Der Kurs ist um %1 ± %2° korrigiert.</translation>
    </message>
    <message>
        <source>not levelled: levelling would correct the heading by %1°.</source>
        <translation>nicht nivelliert: Eine Nivellierung würde den Kurs um %1° korrigieren.</translation>
    </message>
    <message>
        <source>Latitude implied by the vertical gyro: %1 ± %2°.</source>
        <translation>Aus dem vertikalen Gyro abgeleitete Breite: %1 ± %2°.</translation>
    </message>
</context>
<context>
    <name>SessionBrowser</name>
    <message>
        <source>static (Allan deviation)</source>
        <translation>statisch (Allan-Abweichung)</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>kein Ergebnis</translation>
    </message>
    <message>
        <source>no heading: %1</source>
        <translation>kein Kurs: %1</translation>
    </message>
    <message>
        <source>%1 ± %2 (%3)</source>
        <translation>%1 ± %2 (%3)</translation>
    </message>
    <message>
        <source>  %1: %2 ± %3 (1σ)</source>
        <translation>  %1: %2 ± %3 (1σ)</translation>
    </message>
    <message>
        <source>  %1: no heading (%2)</source>
        <translation>  %1: kein Kurs (%2)</translation>
    </message>
    <message>
        <source>no result yet</source>
        <translation>noch kein Ergebnis</translation>
    </message>
    <message>
        <source>Against %1:</source>
        <translation>Gegenüber %1:</translation>
    </message>
    <message>
        <source>  %1: no heading to compare</source>
        <translation>  %1: kein Kurs zum Vergleichen</translation>
    </message>
    <message>
        <source>  %1: %2 − %3 = %4 ± %5 (%6 σ)</source>
        <translation>  %1: %2 − %3 = %4 ± %5 (%6 σ)</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sitzungen</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <source>Select two or more sessions and press Compare.</source>
        <translation>Zwei oder mehr Sitzungen auswählen und „Vergleichen“ drücken.</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Vergleichen</translation>
    </message>
</context>
<context>
    <name>northseek::io</name>
    <message>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbinde</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>verbinde neu</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
</context>
<context>
    <name>northseek::widgets</name>
    <message>
        <source>Static: the table stays put for %1 s (Allan deviation and noise model, no heading)</source>
        <translation>Statisch: Der Tisch bleibt %1 s stehen (Allan-Abweichung und Rauschmodell, kein Kurs)</translation>
    </message>
    <message>
        <source>Continuous rotation at %1 °/s for %2 revolutions</source>
        <translation>Kontinuierliche Drehung mit %1 °/s über %2 Umdrehungen</translation>
    </message>
    <message>
        <source>%1 positions (%2), %3 s each, %4 sweep(s) %5</source>
        <translation>%1 Positionen (%2), je %3 s, %4 Durchgang/Durchgänge %5</translation>
    </message>
    <message>
        <source>forward then back</source>
        <translation>hin und zurück</translation>
    </message>
    <message>
        <source>forward</source>
        <translation>vorwärts</translation>
    </message>
    <message>
        <source>; settle %1 s</source>
        <translation>; Beruhigung %1 s</translation>
    </message>
    <message>
        <source>; warm-up %1 s</source>
        <translation>; Aufwärmen %1 s</translation>
    </message>
    <message>
        <source>; stops once 1σ ≤ %1°</source>
        <translation>; endet, sobald 1σ ≤ %1°</translation>
    </message>
    <message>
        <source>A static run gives no heading: its result is the sensor&apos;s noise (ARW, bias instability).</source>
        <translation>Ein statischer Lauf liefert keinen Kurs: Sein Ergebnis ist das Rauschen des Sensors (ARW, Bias-Instabilität).</translation>
    </message>
    <message>
        <source>Two positions: the heading needs the latitude and the scale factor exactly and cannot tell east from west (the mirror heading fits as well); for comparison only.</source>
        <translation>Zwei Positionen: Der Kurs braucht Breite und Skalenfaktor genau und kann Ost und West nicht unterscheiden (der gespiegelte Kurs passt ebenso); nur zum Vergleich.</translation>
    </message>
    <message>
        <source>Fewer than two distinct positions: no heading can be computed.</source>
        <translation>Weniger als zwei verschiedene Positionen: Es kann kein Kurs berechnet werden.</translation>
    </message>
    <message>
        <source>One forward sweep of %1 dwells: a bias that drifts during the sweep moves the heading (up to 1.4° per deg/h of bias change at 29.5° N) and too few dwells are left to fit the drift; forward then back cancels it.</source>
        <translation>Ein Vorwärtsdurchgang mit %1 Messphasen: Ein während des Durchgangs driftender Bias verschiebt den Kurs (bis zu 1,4° je °/h Bias-Änderung bei 29,5° N), und es bleiben zu wenige Messphasen, um die Drift anzupassen; hin und zurück hebt sie auf.</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::AllanPlot</name>
    <message>
        <source>Cluster time τ (s)</source>
        <translation>Clusterzeit τ (s)</translation>
    </message>
    <message>
        <source>Allan deviation %1 (°/h)</source>
        <translation>Allan-Abweichung %1 (°/h)</translation>
    </message>
    <message>
        <source>Measured %1</source>
        <translation>Gemessene %1</translation>
    </message>
    <message>
        <source>Measured %1 ± CI</source>
        <translation>Gemessene %1 ± KI</translation>
    </message>
    <message>
        <source>Confidence interval</source>
        <translation>Konfidenzintervall</translation>
    </message>
    <message>
        <source>Fitted noise model</source>
        <translation>Angepasstes Rauschmodell</translation>
    </message>
    <message>
        <source>Quantization (slope −1)</source>
        <translation>Quantisierung (Steigung −1)</translation>
    </message>
    <message>
        <source>Angle random walk (−1/2)</source>
        <translation>Winkel-Random-Walk (−1/2)</translation>
    </message>
    <message>
        <source>Bias instability (0)</source>
        <translation>Bias-Instabilität (0)</translation>
    </message>
    <message>
        <source>Rate random walk (+1/2)</source>
        <translation>Drehraten-Random-Walk (+1/2)</translation>
    </message>
    <message>
        <source>Rate ramp (+1)</source>
        <translation>Drehratenrampe (+1)</translation>
    </message>
    <message>
        <source>%1 %2 %3 (not resolved: upper limit)</source>
        <translation>%1 %2 %3 (nicht aufgelöst: Obergrenze)</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::AnalysisText</name>
    <message>
        <source>no Earth-rate signal: the fitted amplitude %1 deg/h is %2 times its noise (%3 deg/h), below the %4 that 99 % of runs without any signal stay under; is the sensitive axis vertical, the table not turning, the gyro saturated, or the run too short for this gyro?</source>
        <translation>kein Erddrehraten-Signal: Die angepasste Amplitude %1 °/h ist das %2-Fache ihres Rauschens (%3 °/h), unter den %4, die 99 % der Läufe ohne jedes Signal nicht überschreiten; steht die empfindliche Achse senkrecht, dreht der Tisch nicht, ist das Gyroskop gesättigt oder der Lauf für dieses Gyroskop zu kurz?</translation>
    </message>
    <message>
        <source>the fitted amplitude %1 +- %2 deg/h is not the Earth rate at latitude %3 deg (%4 deg/h): wrong latitude or scale factor, a saturated or tilted gyro, or bias wander between dwells posing as signal</source>
        <translation>die angepasste Amplitude %1 ± %2 °/h ist nicht die Erddrehrate bei %3° Breite (%4 °/h): falsche Breite oder falscher Skalenfaktor, ein gesättigtes oder geneigtes Gyroskop, oder Bias-Drift zwischen den Messphasen, die als Signal erscheint</translation>
    </message>
    <message>
        <source>no dwell data (no samples with phase dwell or a constant table angle)</source>
        <translation>keine Messphasen-Daten (keine Messwerte mit Phase „dwell“ oder konstantem Tischwinkel)</translation>
    </message>
    <message>
        <source>two-position needs the standard error of each dwell (at least 2 samples each)</source>
        <translation>Zwei-Positionen braucht den Standardfehler jeder Messphase (je mindestens 2 Messwerte)</translation>
    </message>
    <message>
        <source>continuous rotation needs at least one revolution of the table (got %1)</source>
        <translation>kontinuierliche Drehung braucht mindestens eine Umdrehung des Tisches (erhalten: %1)</translation>
    </message>
    <message>
        <source>sigma %1 deg is large: the interval is only approximate</source>
        <translation>Sigma %1° ist groß: Das Intervall ist nur eine Näherung</translation>
    </message>
    <message>
        <source>two-position cannot tell east from west: %1 deg is equally consistent</source>
        <translation>Zwei-Positionen kann Ost und West nicht unterscheiden: %1° passt ebenso gut</translation>
    </message>
    <message>
        <source>fitted %1 points</source>
        <translation>%1 Punkte angepasst</translation>
    </message>
    <message>
        <source>%1 points below tau = %2 s excluded (flatter than white noise: on-chip filtering)</source>
        <translation>%1 Punkte unter tau = %2 s ausgeschlossen (flacher als weißes Rauschen: Filterung im Sensor)</translation>
    </message>
    <message>
        <source>%1 held at the curve&apos;s own bound (C tau^n &lt;= AVAR at every point)</source>
        <translation>%1 an der eigenen Schranke der Kurve gehalten (C tau^n &lt;= AVAR an jedem Punkt)</translation>
    </message>
    <message>
        <source>chi2/dof %1: the IEEE 952 terms do not describe this curve within its noise, every sigma widened by %2</source>
        <translation>chi2/FG %1: Die Terme nach IEEE 952 beschreiben diese Kurve nicht innerhalb ihres Rauschens, jedes Sigma um den Faktor %2 aufgeweitet</translation>
    </message>
    <message>
        <source>the curve has %1 usable points (with confidence intervals); need 3</source>
        <translation>die Kurve hat %1 verwendbare Punkte (mit Konfidenzintervallen); nötig sind 3</translation>
    </message>
    <message>
        <source>no non-negative combination of the five IEEE 952 terms fits this curve</source>
        <translation>keine nichtnegative Kombination der fünf Terme nach IEEE 952 passt zu dieser Kurve</translation>
    </message>
    <message>
        <source>the IEEE 952 model is defined for the Allan variance: fit an oadev, adev or totdev curve</source>
        <translation>das Modell nach IEEE 952 ist für die Allan-Varianz definiert: eine oadev-, adev- oder totdev-Kurve anpassen</translation>
    </message>
    <message>
        <source>needs exactly two positions</source>
        <translation>braucht genau zwei Positionen</translation>
    </message>
    <message>
        <source>the method gave none</source>
        <translation>das Verfahren lieferte keinen</translation>
    </message>
    <message>
        <source>no method could be computed from this session</source>
        <translation>aus dieser Sitzung ließ sich kein Verfahren berechnen</translation>
    </message>
    <message>
        <source>no samples</source>
        <translation>keine Messwerte</translation>
    </message>
    <message>
        <source>the linear drift term costs %1 % in sigma on this plan (%2 deg without it); a forward-then-back order avoids that cost</source>
        <translation>der lineare Driftterm kostet bei diesem Plan %1 % an Sigma (%2° ohne ihn); eine Hin-und-zurück-Reihenfolge vermeidet das</translation>
    </message>
    <message>
        <source>drift not modelled: a linear bias drift of 1 deg/h would shift this heading by %1 deg on this plan (use drift linear or a forward-then-back order)</source>
        <translation>Drift nicht modelliert: Eine lineare Bias-Drift von 1 °/h würde diesen Kurs bei diesem Plan um %1° verschieben (lineare Drift verwenden oder eine Hin-und-zurück-Reihenfolge)</translation>
    </message>
    <message>
        <source>residuals exceed the white noise of the dwells: sigma uses a bias instability of %1 deg/h fitted to them</source>
        <translation>die Residuen übersteigen das weiße Rauschen der Messphasen: Sigma verwendet eine daran angepasste Bias-Instabilität von %1 °/h</translation>
    </message>
    <message>
        <source>residuals are %1 x larger than the noise model predicts (chi2 %2 on %3 dof): sigma widened %4 x</source>
        <translation>die Residuen sind %1-mal größer, als das Rauschmodell vorhersagt (chi2 %2 bei %3 FG): Sigma um den Faktor %4 aufgeweitet</translation>
    </message>
    <message>
        <source>x axis alone: %1</source>
        <translation>x-Achse allein: %1</translation>
    </message>
    <message>
        <source>y axis alone: %1</source>
        <translation>y-Achse allein: %1</translation>
    </message>
    <message>
        <source>the %1 and %2 axes disagree by %3 deg (%4 sigma): one axis is disturbed, or the axes are not at the azimuths assumed (a mounting error inside the IMU)</source>
        <translation>die %1- und die %2-Achse weichen um %3° voneinander ab (%4 Sigma): Eine Achse ist gestört, oder die Achsen stehen nicht bei den angenommenen Azimuten (ein Einbaufehler in der IMU)</translation>
    </message>
    <message>
        <source>not levelled (--level off): the table tilt of %1 deg would move this heading by %2 deg</source>
        <translation>nicht nivelliert (--level off): Die Tischneigung von %1° würde diesen Kurs um %2° verschieben</translation>
    </message>
    <message>
        <source>the vertical gyro implies latitude %1 +- %2 deg, not %3: a wrong latitude, or a z-axis bias of about %4 deg/h (turning about z cannot separate it)</source>
        <translation>das vertikale Gyro ergibt die Breite %1 ± %2°, nicht %3: eine falsche Breite oder ein z-Achsen-Bias von etwa %4 °/h (die Drehung um z kann ihn nicht trennen)</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::BubbleLevel</name>
    <message>
        <source>Tilt: %1</source>
        <translation>Neigung: %1</translation>
    </message>
    <message>
        <source>Tilt %1</source>
        <translation>Neigung %1</translation>
    </message>
    <message>
        <source>no direction (the tilt is within its noise)</source>
        <translation>keine Richtung (die Neigung liegt im Rauschen)</translation>
    </message>
    <message>
        <source>toward %1</source>
        <translation>Richtung %1</translation>
    </message>
    <message>
        <source>Levelled: heading moved %1°</source>
        <translation>Horizontiert: Kurs um %1° verschoben</translation>
    </message>
    <message>
        <source>Not levelled: levelling would move the heading %1°</source>
        <translation>Nicht horizontiert: Horizontieren würde den Kurs um %1° verschieben</translation>
    </message>
    <message>
        <source>Tilt of the table axis from the accelerometers. North (the red notch) is up; the bubble sits toward the azimuth the axis&apos; top end leans to, %1° at the rim.</source>
        <translation>Neigung der Drehtischachse aus den Beschleunigungsmessern. Norden (die rote Kerbe) ist oben; die Blase liegt in Richtung des Azimuts, zu dem sich das obere Ende der Achse neigt, %1° am Rand.</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::CompassDial</name>
    <message>
        <source>Heading %1°</source>
        <translation>Kurs %1°</translation>
    </message>
    <message>
        <source>σ = %1° (1σ)</source>
        <translation>σ = %1° (1σ)</translation>
    </message>
    <message>
        <source>95 %: any direction</source>
        <translation>95 %: jede Richtung</translation>
    </message>
    <message>
        <source>95 %: %1° … %2°</source>
        <translation>95 %: %1° … %2°</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>E</source>
        <translation>O</translation>
    </message>
    <message>
        <source>S</source>
        <translation>S</translation>
    </message>
    <message>
        <source>W</source>
        <translation>W</translation>
    </message>
    <message>
        <source>No heading yet</source>
        <translation>Noch kein Kurs</translation>
    </message>
    <message>
        <source>Waiting for data</source>
        <translation>Warte auf Daten</translation>
    </message>
    <message>
        <source>was %1° by %2</source>
        <translation>vorher %1° nach %2</translation>
    </message>
    <message>
        <source>N-position fit</source>
        <translation>N-Positionen-Ausgleich</translation>
    </message>
    <message>
        <source>two-position method</source>
        <translation>Zwei-Positionen-Verfahren</translation>
    </message>
    <message>
        <source>four-position method</source>
        <translation>Vier-Positionen-Verfahren</translation>
    </message>
    <message>
        <source>Kalman filter</source>
        <translation>Kalman-Filter</translation>
    </message>
    <message>
        <source>continuous rotation</source>
        <translation>kontinuierliche Drehung</translation>
    </message>
    <message>
        <source>by the %1</source>
        <translation>nach %1</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::DevicePanel</name>
    <message>
        <source>Simulated bench</source>
        <translation>Simulierter Prüfstand</translation>
    </message>
    <message>
        <source>Hardware</source>
        <translation>Hardware</translation>
    </message>
    <message>
        <source>A simulated turntable and gyro on pseudo-terminals, speaking the real protocols.</source>
        <translation>Ein simulierter Drehtisch und Gyro an Pseudo-Terminals, mit den echten Protokollen.</translation>
    </message>
    <message>
        <source>Noise model of the gyro: simulated on the bench, used by the planner, and recorded with the session, whose estimates weigh the dwells by it.</source>
        <translation>Rauschmodell des Gyros: auf dem Prüfstand simuliert, vom Planer verwendet und mit der Sitzung gespeichert, deren Schätzungen die Messpositionen danach gewichten.</translation>
    </message>
    <message>
        <source>Sensor file…</source>
        <translation>Sensordatei…</translation>
    </message>
    <message>
        <source>Gyro sensor file</source>
        <translation>Gyro-Sensordatei</translation>
    </message>
    <message>
        <source>Sensor or Allan JSON (*.json);;All files (*)</source>
        <translation>Sensor- oder Allan-JSON (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Gyro noise model:</source>
        <translation>Gyro-Rauschmodell:</translation>
    </message>
    <message>
        <source>Simulated seconds per wall-clock second.</source>
        <translation>Simulierte Sekunden pro Sekunde Echtzeit.</translation>
    </message>
    <message>
        <source>Turntable protocol:</source>
        <translation>Drehtisch-Protokoll:</translation>
    </message>
    <message>
        <source>Gyro protocol:</source>
        <translation>Gyro-Protokoll:</translation>
    </message>
    <message>
        <source>True heading:</source>
        <translation>Wahrer Kurs:</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Startwert:</translation>
    </message>
    <message>
        <source>Speed-up:</source>
        <translation>Beschleunigung:</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>Drehtisch</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>List the serial ports again</source>
        <translation>Die seriellen Schnittstellen neu auflisten</translation>
    </message>
    <message>
        <source>Protocol:</source>
        <translation>Protokoll:</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Schnittstelle:</translation>
    </message>
    <message>
        <source>Baud:</source>
        <translation>Baud:</translation>
    </message>
    <message>
        <source>Gyro</source>
        <translation>Gyro</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <source>from the device</source>
        <translation>vom Gerät</translation>
    </message>
    <message>
        <source>Output rate:</source>
        <translation>Ausgaberate:</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>Verbindung</translation>
    </message>
    <message>
        <source>Turntable:</source>
        <translation>Drehtisch:</translation>
    </message>
    <message>
        <source>Gyro:</source>
        <translation>Gyro:</translation>
    </message>
    <message>
        <source>Stream:</source>
        <translation>Datenstrom:</translation>
    </message>
    <message>
        <source>Turntable: no port given (pick one or type a path such as /dev/ttyUSB0).</source>
        <translation>Drehtisch: keine Schnittstelle angegeben (eine wählen oder einen Pfad wie /dev/ttyUSB0 eingeben).</translation>
    </message>
    <message>
        <source>Gyro: no port given (pick one or type a path such as /dev/ttyUSB1).</source>
        <translation>Gyro: keine Schnittstelle angegeben (eine wählen oder einen Pfad wie /dev/ttyUSB1 eingeben).</translation>
    </message>
    <message>
        <source>Turntable and gyro cannot share the port %1.</source>
        <translation>Drehtisch und Gyro können sich die Schnittstelle %1 nicht teilen.</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbinde</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>verbunden</translation>
    </message>
    <message>
        <source>reconnecting</source>
        <translation>verbinde neu</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>%1 Hz, %2 samples, %3 dropped in %4 gaps</source>
        <translation>%1 Hz, %2 Abtastwerte, %3 verloren in %4 Lücken</translation>
    </message>
    <message>
        <source>no data</source>
        <translation>keine Daten</translation>
    </message>
    <message>
        <source>Recorded with</source>
        <translation>Aufgezeichnet mit</translation>
    </message>
    <message>
        <source>Simulated bench: true heading %1°, seed %2, speed-up %3×</source>
        <translation>Simulierter Prüfstand: wahrer Kurs %1°, Startwert %2, Beschleunigung %3×</translation>
    </message>
    <message>
        <source>Gyro noise model: %1</source>
        <translation>Rauschmodell des Gyros: %1</translation>
    </message>
    <message>
        <source>%1: %2 (protocol %3, port %4)</source>
        <translation>%1: %2 (Protokoll %3, Anschluss %4)</translation>
    </message>
    <message>
        <source>not identified</source>
        <translation>nicht identifiziert</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>aufgezeichnet</translation>
    </message>
    <message>
        <source>Simulated model (no serial bench): true heading %1°, seed %2</source>
        <translation>Simuliertes Modell (ohne seriellen Prüfstand): wahrer Kurs %1°, Startwert %2</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Open the port and ask which device answers (identify queries only: nothing moves). Start needs both devices connected.</source>
        <translation>Anschluss öffnen und fragen, welches Gerät antwortet (nur Identifikationsabfragen: nichts bewegt sich). Start braucht beide Geräte verbunden.</translation>
    </message>
    <message>
        <source>Turntable not connected: press Connect beside it first (Start creates no session and moves nothing until both devices are identified).</source>
        <translation>Drehtisch nicht verbunden: zuerst daneben auf „Verbinden“ drücken (Start legt keine Sitzung an und bewegt nichts, bis beide Geräte identifiziert sind).</translation>
    </message>
    <message>
        <source>Gyro not connected: press Connect beside it first (Start creates no session and moves nothing until both devices are identified).</source>
        <translation>Gyro nicht verbunden: zuerst daneben auf „Verbinden“ drücken (Start legt keine Sitzung an und bewegt nichts, bis beide Geräte identifiziert sind).</translation>
    </message>
    <message>
        <source>Identified ✓</source>
        <translation>Identifiziert ✓</translation>
    </message>
    <message>
        <source>no port given</source>
        <translation>kein Anschluss angegeben</translation>
    </message>
    <message>
        <source>asking %1…</source>
        <translation>frage %1…</translation>
    </message>
    <message>
        <source>answers as %1, not %2: choose %1 above</source>
        <translation>antwortet als %1, nicht %2: oben %1 wählen</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::EventText</name>
    <message>
        <source>plan &quot;%1&quot; (%2): %3 step(s), %4 s of gyro time</source>
        <translation>Plan „%1“ (%2): %3 Schritt(e), %4 s Gyro-Zeit</translation>
    </message>
    <message>
        <source>homing the turntable</source>
        <translation>Drehtisch fährt Referenzpunkt an</translation>
    </message>
    <message>
        <source>turntable homed (at %1 deg)</source>
        <translation>Drehtisch referenziert (bei %1°)</translation>
    </message>
    <message>
        <source>move to %1 deg</source>
        <translation>Fahrt auf %1°</translation>
    </message>
    <message>
        <source>rotate at %1 deg/s</source>
        <translation>Drehung mit %1 °/s</translation>
    </message>
    <message>
        <source>stop rotation</source>
        <translation>Drehung anhalten</translation>
    </message>
    <message>
        <source>warm-up done</source>
        <translation>Aufwärmen beendet</translation>
    </message>
    <message>
        <source>position %1/%2 at %3 deg done: %4 samples, mean %5 deg/s</source>
        <translation>Position %1/%2 bei %3° fertig: %4 Messwerte, Mittel %5 °/s</translation>
    </message>
    <message>
        <source>sigma %1 deg reached the target %2 deg: stopping early</source>
        <translation>Sigma %1° hat das Ziel %2° erreicht: vorzeitiges Ende</translation>
    </message>
    <message>
        <source>%1: heading %2 deg, sigma %3 deg</source>
        <translation>%1: Kurs %2°, Sigma %3°</translation>
    </message>
    <message>
        <source>aborted by the operator</source>
        <translation>vom Bediener abgebrochen</translation>
    </message>
    <message>
        <source>paused by the operator</source>
        <translation>vom Bediener angehalten</translation>
    </message>
    <message>
        <source>the experiment was closed</source>
        <translation>das Experiment wurde geschlossen</translation>
    </message>
    <message>
        <source>the plan has no steps</source>
        <translation>der Plan hat keine Schritte</translation>
    </message>
    <message>
        <source>repeating position %1/%2</source>
        <translation>Position %1/%2 wird wiederholt</translation>
    </message>
    <message>
        <source>cannot resume yet: waiting for %1</source>
        <translation>Fortsetzen noch nicht möglich: warte auf %1</translation>
    </message>
    <message>
        <source>devices did not connect within %1 s: %2</source>
        <translation>Geräte haben sich nicht innerhalb von %1 s verbunden: %2</translation>
    </message>
    <message>
        <source>devices did not connect within %1 s</source>
        <translation>Geräte haben sich nicht innerhalb von %1 s verbunden</translation>
    </message>
    <message>
        <source>%1 on %2: the port opened, but nothing that arrived identified the device (wrong device, protocol or baud rate, or no device powered?)</source>
        <translation>%1 an %2: Der Anschluss ließ sich öffnen, aber nichts Empfangenes identifizierte das Gerät (falsches Gerät, Protokoll oder Baudrate, oder kein Gerät eingeschaltet?)</translation>
    </message>
    <message>
        <source>turntable did not finish homing within %1 s</source>
        <translation>Drehtisch hat den Referenzpunkt nicht innerhalb von %1 s erreicht</translation>
    </message>
    <message>
        <source>turntable did not reach %1 deg within %2 s (at %3 deg)</source>
        <translation>Drehtisch hat %1° nicht innerhalb von %2 s erreicht (bei %3°)</translation>
    </message>
    <message>
        <source>gyro sample interval now %1 s (was %2 s): the output rate changed, no data lost</source>
        <translation>Gyro-Abtastintervall jetzt %1 s (vorher %2 s): Die Ausgaberate hat sich geändert, keine Daten verloren</translation>
    </message>
    <message>
        <source>gyro data gap of %1 s after t = %2 s (%3 sample(s) missing)</source>
        <translation>Gyro-Datenlücke von %1 s nach t = %2 s (%3 Messwert(e) fehlen)</translation>
    </message>
    <message>
        <source>this dwell has lost %1 s of %2 s (repeated past %3 s)</source>
        <translation>diese Messphase hat %1 s von %2 s verloren (wiederholt ab %3 s)</translation>
    </message>
    <message>
        <source>this dwell has lost %1 s</source>
        <translation>diese Messphase hat %1 s verloren</translation>
    </message>
    <message>
        <source>gyro data gaps: position %1/%2 lost %3 s of its %4 s dwell (limit %5 s) after %6 repeat(s) (at most %7, throwing away at most %8 s of gyro time)</source>
        <translation>Gyro-Datenlücken: Position %1/%2 hat %3 s ihrer %4 s Messphase verloren (Grenze %5 s) nach %6 Wiederholung(en) (höchstens %7, höchstens %8 s Gyro-Zeit verworfen)</translation>
    </message>
    <message>
        <source>check the gyro link</source>
        <translation>Gyro-Verbindung prüfen</translation>
    </message>
    <message>
        <source>dwell lost %1 s to gaps (limit %2 s): repeating position %3/%4 (repeat %5 of at most %6)</source>
        <translation>Messphase hat %1 s durch Lücken verloren (Grenze %2 s): Position %3/%4 wird wiederholt (Wiederholung %5 von höchstens %6)</translation>
    </message>
    <message>
        <source>gyro: %1 short data gap(s) since t = %2 s: %3 sample(s), %4 s missing (the longest interval %5 s)</source>
        <translation>Gyro: %1 kurze Datenlücke(n) seit t = %2 s: %3 Messwert(e), %4 s fehlen (längstes Intervall %5 s)</translation>
    </message>
    <message>
        <source>%1 lost while homing: %2</source>
        <translation>%1 beim Referenzieren verloren: %2</translation>
    </message>
    <message>
        <source>%1 lost: %2; waiting up to %3 s for it to come back</source>
        <translation>%1 verloren: %2; warte bis zu %3 s auf die Rückkehr</translation>
    </message>
    <message>
        <source>%1 did not come back within %2 s (%3)</source>
        <translation>%1 ist nicht innerhalb von %2 s zurückgekehrt (%3)</translation>
    </message>
    <message>
        <source>%1 reconnected</source>
        <translation>%1 wieder verbunden</translation>
    </message>
    <message>
        <source>link lost</source>
        <translation>Verbindung verloren</translation>
    </message>
    <message>
        <source>event log row skipped: %1</source>
        <translation>Zeile des Ereignisprotokolls übersprungen: %1</translation>
    </message>
    <message>
        <source>sample row skipped: %1</source>
        <translation>Messwertzeile übersprungen: %1</translation>
    </message>
    <message>
        <source>cannot record: %1</source>
        <translation>Aufzeichnung nicht möglich: %1</translation>
    </message>
    <message>
        <source>turntable: %1</source>
        <translation>Drehtisch: %1</translation>
    </message>
    <message>
        <source>gyro: %1</source>
        <translation>Gyro: %1</translation>
    </message>
    <message>
        <source>%1 on %2: %3</source>
        <translation>%1 an %2: %3</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>bereit</translation>
    </message>
    <message>
        <source>connecting</source>
        <translation>verbinde</translation>
    </message>
    <message>
        <source>homing</source>
        <translation>Referenzfahrt</translation>
    </message>
    <message>
        <source>warm-up</source>
        <translation>Aufwärmen</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>settling</source>
        <translation>Beruhigung</translation>
    </message>
    <message>
        <source>dwelling</source>
        <translation>Messung</translation>
    </message>
    <message>
        <source>computing</source>
        <translation>Berechnung</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>pausiert</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fehlgeschlagen</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>gyro</source>
        <translation>Gyro</translation>
    </message>
    <message>
        <source>turntable</source>
        <translation>Drehtisch</translation>
    </message>
    <message>
        <source>positions</source>
        <translation>Positionen</translation>
    </message>
    <message>
        <source>continuous</source>
        <translation>kontinuierlich</translation>
    </message>
    <message>
        <source>static</source>
        <translation>statisch</translation>
    </message>
    <message>
        <source>fit</source>
        <translation>Ausgleich</translation>
    </message>
    <message>
        <source>four-position</source>
        <translation>Vier-Positionen</translation>
    </message>
    <message>
        <source>two-position</source>
        <translation>Zwei-Positionen</translation>
    </message>
    <message>
        <source>kalman</source>
        <translation>Kalman</translation>
    </message>
    <message>
        <source>state</source>
        <comment>event kind</comment>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>move</source>
        <comment>event kind</comment>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>position</source>
        <comment>event kind</comment>
        <translation>Position</translation>
    </message>
    <message>
        <source>fault</source>
        <comment>event kind</comment>
        <translation>Störung</translation>
    </message>
    <message>
        <source>recovery</source>
        <comment>event kind</comment>
        <translation>Wiederherstellung</translation>
    </message>
    <message>
        <source>estimate</source>
        <comment>event kind</comment>
        <translation>Schätzung</translation>
    </message>
    <message>
        <source>info</source>
        <comment>event kind</comment>
        <translation>Info</translation>
    </message>
    <message>
        <source>error</source>
        <comment>event kind</comment>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>continuous rotation at %1x: the table angle is modelled from host timing, which a speed-up magnifies; expect a heading bias of degrees that the sigma does not include (run continuous plans at 5x or less)</source>
        <translation>kontinuierliche Drehung mit %1-facher Geschwindigkeit: Der Tischwinkel wird aus der Rechnerzeit modelliert, was eine Beschleunigung verstärkt; ein Kursfehler von mehreren Grad ist zu erwarten, den das Sigma nicht enthält (kontinuierliche Pläne höchstens 5-fach laufen lassen)</translation>
    </message>
    <message>
        <source>turntable has no reference position: home it before measuring</source>
        <translation>Drehtisch hat keine Referenzposition: vor dem Messen referenzieren</translation>
    </message>
    <message>
        <source>turntable controller is NOT REFERENCED: home it before measuring</source>
        <translation>Drehtisch-Steuerung ist NICHT REFERENZIERT: vor dem Messen referenzieren</translation>
    </message>
    <message>
        <source>no reference position (home the device first) (%1)</source>
        <translation>keine Referenzposition (Gerät zuerst referenzieren) (%1)</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>closed</source>
        <translation>geschlossen</translation>
    </message>
    <message>
        <source>opening %1</source>
        <translation>öffne %1</translation>
    </message>
    <message>
        <source>gave up after %1 s: %2</source>
        <translation>nach %1 s aufgegeben: %2</translation>
    </message>
    <message>
        <source>%1; retry %2 in %3 s</source>
        <translation>%1; Versuch %2 in %3 s</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::HeadingConvergencePlot</name>
    <message>
        <source>Heading (°)</source>
        <translation>Kurs (°)</translation>
    </message>
    <message>
        <source>1σ (°)</source>
        <translation>1σ (°)</translation>
    </message>
    <message>
        <source>Elapsed time (h:mm:ss)</source>
        <translation>Vergangene Zeit (h:mm:ss)</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>Schätzung</translation>
    </message>
    <message>
        <source>Estimate ± 1σ</source>
        <translation>Schätzung ± 1σ</translation>
    </message>
    <message>
        <source>Estimator 1σ</source>
        <translation>1σ des Schätzers</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>True heading (sim.)</source>
        <translation>Wahrer Kurs (Sim.)</translation>
    </message>
    <message>
        <source>Planner σ</source>
        <translation>σ laut Planer</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::ManualControl</name>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>◀ Jog −</source>
        <translation>◀ Tippen −</translation>
    </message>
    <message>
        <source>Jog + ▶</source>
        <translation>Tippen + ▶</translation>
    </message>
    <message>
        <source>Go to</source>
        <translation>Anfahren</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Referenzfahrt</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Step:</source>
        <translation>Schritt:</translation>
    </message>
    <message>
        <source>Angle:</source>
        <translation>Winkel:</translation>
    </message>
    <message>
        <source>error: %1</source>
        <translation>Fehler: %1</translation>
    </message>
    <message>
        <source>the run holds the turntable</source>
        <translation>der Lauf belegt den Drehtisch</translation>
    </message>
    <message>
        <source>no turntable port given (Devices panel)</source>
        <translation>kein Drehtisch-Anschluss angegeben (Gerätebereich)</translation>
    </message>
    <message>
        <source>connected: %1</source>
        <translation>verbunden: %1</translation>
    </message>
    <message>
        <source>at %1</source>
        <translation>bei %1</translation>
    </message>
    <message>
        <source>warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>connecting to the %1 turntable on %2</source>
        <translation>verbinde mit dem %1-Drehtisch an %2</translation>
    </message>
    <message>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <source>%1 refused: the turntable is not connected</source>
        <translation>%1 abgelehnt: Der Drehtisch ist nicht verbunden</translation>
    </message>
    <message>
        <source>jog</source>
        <translation>Tippen</translation>
    </message>
    <message>
        <source>jog by %1</source>
        <translation>Tippen um %1</translation>
    </message>
    <message>
        <source>home</source>
        <translation>Referenzfahrt</translation>
    </message>
    <message>
        <source>go to</source>
        <translation>Anfahren</translation>
    </message>
    <message>
        <source>move to %1</source>
        <translation>Fahrt auf %1</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>Turntable: no port set (Devices panel, hardware)</source>
        <translation>Drehtisch: kein Anschluss eingestellt (Gerätebereich, Hardware)</translation>
    </message>
    <message>
        <source>Turntable: %1 on %2</source>
        <translation>Drehtisch: %1 an %2</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PlanPanel</name>
    <message>
        <source>Custom</source>
        <translation>Eigener Plan</translation>
    </message>
    <message>
        <source>Open…</source>
        <translation>Öffnen…</translation>
    </message>
    <message>
        <source>Load a plan JSON file</source>
        <translation>Eine Plan-Datei (JSON) laden</translation>
    </message>
    <message>
        <source>Save…</source>
        <translation>Speichern…</translation>
    </message>
    <message>
        <source>Save this plan as JSON</source>
        <translation>Diesen Plan als JSON speichern</translation>
    </message>
    <message>
        <source>Positions</source>
        <translation>Positionen</translation>
    </message>
    <message>
        <source>Continuous rotation</source>
        <translation>Kontinuierliche Drehung</translation>
    </message>
    <message>
        <source>Static (Allan)</source>
        <translation>Statisch (Allan)</translation>
    </message>
    <message>
        <source>e.g. 0, 90, 180, 270</source>
        <translation>z. B. 0, 90, 180, 270</translation>
    </message>
    <message>
        <source>Forward</source>
        <translation>Vorwärts</translation>
    </message>
    <message>
        <source>Forward then back</source>
        <translation>Vorwärts, dann zurück</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>run the whole plan</source>
        <translation>ganzen Plan ausführen</translation>
    </message>
    <message>
        <source>Stop early once the live 1σ reaches this.</source>
        <translation>Vorzeitig anhalten, sobald die laufende 1σ diesen Wert erreicht.</translation>
    </message>
    <message>
        <source>End settling once the rate is steady</source>
        <translation>Beruhigung beenden, sobald die Drehrate stabil ist</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Scheme:</source>
        <translation>Verfahren:</translation>
    </message>
    <message>
        <source>Positions (°):</source>
        <translation>Positionen (°):</translation>
    </message>
    <message>
        <source>Dwell per position:</source>
        <translation>Messdauer je Position:</translation>
    </message>
    <message>
        <source>Settle after move:</source>
        <translation>Beruhigung nach Bewegung:</translation>
    </message>
    <message>
        <source>Sweeps:</source>
        <translation>Durchläufe:</translation>
    </message>
    <message>
        <source>Order:</source>
        <translation>Reihenfolge:</translation>
    </message>
    <message>
        <source>Rotation rate:</source>
        <translation>Drehrate des Tischs:</translation>
    </message>
    <message>
        <source>Revolutions:</source>
        <translation>Umdrehungen:</translation>
    </message>
    <message>
        <source>Duration:</source>
        <translation>Dauer:</translation>
    </message>
    <message>
        <source>Warm-up:</source>
        <translation>Aufwärmen:</translation>
    </message>
    <message>
        <source>Stop at σ:</source>
        <translation>Anhalten bei σ:</translation>
    </message>
    <message>
        <source> ° N</source>
        <translation> ° N</translation>
    </message>
    <message>
        <source>Site latitude, north positive.</source>
        <translation>Geografische Breite des Standorts, Nord positiv.</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose the folder sessions are recorded into</source>
        <translation>Den Ordner wählen, in den Sitzungen aufgezeichnet werden</translation>
    </message>
    <message>
        <source>Latitude:</source>
        <translation>Breite:</translation>
    </message>
    <message>
        <source>Record into:</source>
        <translation>Aufzeichnen nach:</translation>
    </message>
    <message>
        <source>Open plan</source>
        <translation>Plan öffnen</translation>
    </message>
    <message>
        <source>Plans (*.json)</source>
        <translation>Pläne (*.json)</translation>
    </message>
    <message>
        <source>Save plan</source>
        <translation>Plan speichern</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Record sessions into</source>
        <translation>Sitzungen aufzeichnen nach</translation>
    </message>
    <message>
        <source>Positions: &quot;%1&quot; is not a number (write angles in degrees, separated by commas).</source>
        <translation>Positionen: „%1“ ist keine Zahl (Winkel in Grad, durch Kommas getrennt, angeben).</translation>
    </message>
    <message>
        <source>Static recording of %1 (h:mm:ss) for the Allan deviation: no heading.</source>
        <translation>Statische Aufzeichnung von %1 (h:mm:ss) für die Allan-Abweichung: kein Kurs.</translation>
    </message>
    <message>
        <source>Sensor %1, %2: σ ≈ %3° after %4 (h:mm:ss); %5° needs %6.</source>
        <translation>Sensor %1, %2: σ ≈ %3° nach %4 (h:mm:ss); %5° braucht %6.</translation>
    </message>
    <message>
        <source>closed form</source>
        <translation>geschlossene Form</translation>
    </message>
    <message>
        <source>covariance model</source>
        <translation>Kovarianzmodell</translation>
    </message>
    <message>
        <source>Sensor %1, %2: σ ≈ %3° after %4 (h:mm:ss); this plan never reaches %5°.</source>
        <translation>Sensor %1, %2: σ ≈ %3° nach %4 (h:mm:ss); dieser Plan erreicht %5° nie.</translation>
    </message>
    <message>
        <source>Plan of the replayed session</source>
        <translation>Plan der wiedergegebenen Sitzung</translation>
    </message>
    <message>
        <source>(no name)</source>
        <translation>(ohne Namen)</translation>
    </message>
    <message>
        <source>Latitude: %1° N</source>
        <translation>Breite: %1° N</translation>
    </message>
    <message>
        <source>Assumes %1 horizontal gyro axes fused (x and y).</source>
        <translation>Annahme: %1 horizontale Gyro-Achsen fusioniert (x und y).</translation>
    </message>
    <message>
        <source>Assumes the x axis alone: this plan&apos;s estimator uses one of the %1 horizontal gyro axes.</source>
        <translation>Annahme: nur die x-Achse; der Schätzer dieses Plans nutzt eine der %1 horizontalen Gyro-Achsen.</translation>
    </message>
    <message>
        <source>Assumes one gyro axis.</source>
        <translation>Annahme: eine Gyro-Achse.</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PlanText</name>
    <message>
        <source>Carousel 30 deg/s</source>
        <translation>Karussell 30 °/s</translation>
    </message>
    <message>
        <source>Carousel 30 deg/s, alternating</source>
        <translation>Karussell 30 °/s, wechselnd</translation>
    </message>
    <message>
        <source>Continuous rotation</source>
        <translation>Kontinuierliche Drehung</translation>
    </message>
    <message>
        <source>Forward-back 8-position</source>
        <translation>8 Positionen hin und zurück</translation>
    </message>
    <message>
        <source>Four-position</source>
        <translation>Vier Positionen</translation>
    </message>
    <message>
        <source>Maytagging (180 deg flips)</source>
        <translation>Maytagging (180°-Wenden)</translation>
    </message>
    <message>
        <source>Static 1-hour Allan run</source>
        <translation>Statischer Allan-Lauf, 1 Stunde</translation>
    </message>
    <message>
        <source>36-position (Liu et al. 2014)</source>
        <translation>36 Positionen (Liu et al. 2014)</translation>
    </message>
    <message>
        <source>Two-position (paper eq. 9)</source>
        <translation>Zwei Positionen (Artikel Gl. 9)</translation>
    </message>
    <message>
        <source>Carouseling at 30 deg/s (5 revolutions a minute) for 2 h in one direction: the Earth signal at 1/12 Hz, far above the bias&apos;s 1/f corner. A leak of the table rate through misalignment stays in the bias; a once-per-revolution wobble in proportion to the rate cannot be told from the heading (METHOD.md section 3.5).</source>
        <translation>Karussell mit 30 °/s (5 Umdrehungen pro Minute) für 2 h in einer Richtung: das Erdsignal bei 1/12 Hz, weit über der 1/f-Eckfrequenz des Bias. Ein Übersprechen der Tischdrehrate durch Fehlausrichtung bleibt im Bias; ein Taumeln einmal pro Umdrehung proportional zur Drehrate ist vom Kurs nicht zu unterscheiden (METHOD.md Abschnitt 3.5).</translation>
    </message>
    <message>
        <source>Carouseling at 30 deg/s for 2 h, the direction reversed every 2 revolutions: the table-rate leak and a once-per-revolution wobble change sign with the direction and are fitted apart from the bias and the heading (METHOD.md section 3.5); each reversal leaves about 2 s of ramp out of the fit (7 % of the time at this reversal rate; plan recommends the fewest reversals that keep it under 5 %).</source>
        <translation>Karussell mit 30 °/s für 2 h, Drehrichtung alle 2 Umdrehungen umgekehrt: Das Übersprechen der Tischdrehrate und ein Taumeln einmal pro Umdrehung wechseln mit der Richtung das Vorzeichen und werden getrennt von Bias und Kurs angepasst (METHOD.md Abschnitt 3.5); jede Umkehr lässt etwa 2 s Rampe aus der Anpassung heraus (7 % der Zeit bei dieser Umkehrrate; plan empfiehlt die wenigsten Umkehrungen, die unter 5 % bleiben).</translation>
    </message>
    <message>
        <source>Carouseling at 6 deg/s (one revolution a minute) for 60 revolutions: the heading from every sample, no settling wasted.</source>
        <translation>Karussell mit 6 °/s (eine Umdrehung pro Minute) über 60 Umdrehungen: der Kurs aus jedem Messwert, keine Beruhigungszeit verschenkt.</translation>
    </message>
    <message>
        <source>8 positions 45 deg apart, forward then back, 2 min each: a linear bias drift cancels.</source>
        <translation>8 Positionen im Abstand von 45°, hin und zurück, je 2 min: Eine lineare Bias-Drift hebt sich auf.</translation>
    </message>
    <message>
        <source>0/90/180/270 deg, 5 min each: atan2 of the differences, no latitude needed.</source>
        <translation>0/90/180/270°, je 5 min: atan2 der Differenzen, keine Breite nötig.</translation>
    </message>
    <message>
        <source>Maytagging: the axis flipped 180 deg back and forth with short dwells, 0/180 then 90/270, for about 2 h; each flip pair differences out the bias over seconds, and the two pairs give both components of the heading (GLS fit with the sensor&apos;s noise model).</source>
        <translation>Maytagging: die Achse mit kurzen Messphasen um 180° hin und her gewendet, 0/180 dann 90/270, etwa 2 h lang; jedes Wendepaar hebt den Bias über Sekunden auf, und die beiden Paare liefern beide Komponenten des Kurses (GLS-Anpassung mit dem Rauschmodell des Sensors).</translation>
    </message>
    <message>
        <source>The table stays put for one hour: input for the Allan deviation and the noise model.</source>
        <translation>Der Tisch bleibt eine Stunde stehen: Eingabe für die Allan-Abweichung und das Rauschmodell.</translation>
    </message>
    <message>
        <source>36 positions 10 deg apart, 180 s each (about 2 h), as in the paper&apos;s experiment; analysed with the linear least-squares fit.</source>
        <translation>36 Positionen im Abstand von 10°, je 180 s (etwa 2 h), wie im Experiment des Artikels; ausgewertet mit der linearen Ausgleichsrechnung.</translation>
    </message>
    <message>
        <source>0 and 180 deg, 30 min each. For comparison only: needs the latitude exactly and cannot tell east from west.</source>
        <translation>0 und 180°, je 30 min. Nur zum Vergleich: braucht die Breite genau und kann Ost und West nicht unterscheiden.</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PlotWidget</name>
    <message>
        <source>cannot write %1: %2</source>
        <translation>%1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>Save as PNG…</source>
        <translation>Als PNG speichern…</translation>
    </message>
    <message>
        <source>Save plot as PNG</source>
        <translation>Diagramm als PNG speichern</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <source>Save plot</source>
        <translation>Diagramm speichern</translation>
    </message>
    <message>
        <source>Save data as CSV…</source>
        <translation>Daten als CSV speichern…</translation>
    </message>
    <message>
        <source>Save plot data as CSV</source>
        <translation>Diagrammdaten als CSV speichern</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::PredictionPlot</name>
    <message>
        <source>Total time (h:mm)</source>
        <translation>Gesamtzeit (h:mm)</translation>
    </message>
    <message>
        <source>Predicted 1σ (°)</source>
        <translation>Vorhergesagte 1σ (°)</translation>
    </message>
    <message>
        <source>Predicted σ</source>
        <translation>Vorhergesagte σ</translation>
    </message>
    <message>
        <source>Target</source>
        <translation>Ziel</translation>
    </message>
    <message>
        <source>Plan end</source>
        <translation>Planende</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::RateAnglePlot</name>
    <message>
        <source>°/h</source>
        <translation>°/h</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>Mean rate (%1)</source>
        <translation>Mittlere Drehrate (%1)</translation>
    </message>
    <message>
        <source>Residual (%1)</source>
        <translation>Residuum (%1)</translation>
    </message>
    <message>
        <source>Table angle (°)</source>
        <translation>Tischwinkel (°)</translation>
    </message>
    <message>
        <source>Raw dwell samples</source>
        <translation>Rohwerte der Messphasen</translation>
    </message>
    <message>
        <source>Position mean ± 95 %</source>
        <translation>Positionsmittel ± 95 %</translation>
    </message>
    <message>
        <source>Fitted sinusoid</source>
        <translation>Angepasste Sinuskurve</translation>
    </message>
    <message>
        <source>Rate (%1)</source>
        <translation>Drehrate (%1)</translation>
    </message>
    <message>
        <source>Resid. (%1)</source>
        <translation>Resid. (%1)</translation>
    </message>
    <message>
        <source>x: mean ± 95 %</source>
        <translation>x: Positionsmittel ± 95 %</translation>
    </message>
    <message>
        <source>x: fitted sinusoid</source>
        <translation>x: angepasste Sinuskurve</translation>
    </message>
    <message>
        <source>y: mean ± 95 %</source>
        <translation>y: Positionsmittel ± 95 %</translation>
    </message>
    <message>
        <source>y: fitted sinusoid</source>
        <translation>y: angepasste Sinuskurve</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::RateTimePlot</name>
    <message>
        <source>Filtered (%1)</source>
        <translation>Gefiltert (%1)</translation>
    </message>
    <message>
        <source>Temperature (°C)</source>
        <translation>Temperatur (°C)</translation>
    </message>
    <message>
        <source>Temperature</source>
        <translation>Temperatur</translation>
    </message>
    <message>
        <source>°/h</source>
        <translation>°/h</translation>
    </message>
    <message>
        <source>°/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <source>Gyro time (h:mm:ss)</source>
        <translation>Gyro-Zeit (h:mm:ss)</translation>
    </message>
    <message>
        <source>Rate (%1)</source>
        <translation>Drehrate (%1)</translation>
    </message>
    <message>
        <source>Table angle (°)</source>
        <translation>Tischwinkel (°)</translation>
    </message>
    <message>
        <source>Raw rate</source>
        <translation>Rohdrehrate</translation>
    </message>
    <message>
        <source>Filtered rate</source>
        <translation>Gefilterte Drehrate</translation>
    </message>
    <message>
        <source>Table angle</source>
        <translation>Drehtischwinkel</translation>
    </message>
    <message>
        <source>Moving</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <source>Settling</source>
        <translation>Beruhigung</translation>
    </message>
    <message>
        <source>Dwell</source>
        <translation>Messung</translation>
    </message>
    <message>
        <source>x gyro (%1)</source>
        <translation>x-Gyro (%1)</translation>
    </message>
    <message>
        <source>y gyro (%1)</source>
        <translation>y-Gyro (%1)</translation>
    </message>
    <message>
        <source>z gyro (%1)</source>
        <translation>z-Gyro (%1)</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::SerialConsole</name>
    <message>
        <source>no flow control</source>
        <translation>keine Flusssteuerung</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>&gt; what was sent, &lt; what came back</source>
        <translation>&gt; was gesendet wurde, &lt; was zurückkam</translation>
    </message>
    <message>
        <source>command, e.g. /1 get pos  (escapes: \r \n \xNN)</source>
        <translation>Befehl, z. B. /1 get pos  (Escapes: \r \n \xNN)</translation>
    </message>
    <message>
        <source>no line end</source>
        <translation>kein Zeilenende</translation>
    </message>
    <message>
        <source>Appended to each line sent</source>
        <translation>An jede gesendete Zeile angehängt</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Senden</translation>
    </message>
    <message>
        <source>port closed: %1</source>
        <translation>Anschluss geschlossen: %1</translation>
    </message>
    <message>
        <source>the run holds the port</source>
        <translation>der Lauf belegt den Anschluss</translation>
    </message>
    <message>
        <source>no port given for the %1 (Devices panel)</source>
        <translation>kein Anschluss für %1 angegeben (Gerätebereich)</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>opened %1 at %2 baud</source>
        <translation>%1 mit %2 Baud geöffnet</translation>
    </message>
    <message>
        <source>closed %1</source>
        <translation>%1 geschlossen</translation>
    </message>
    <message>
        <source>open the port first</source>
        <translation>zuerst den Anschluss öffnen</translation>
    </message>
    <message>
        <source>write to %1 failed: %2</source>
        <translation>Schreiben auf %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <source>no port set</source>
        <translation>kein Anschluss eingestellt</translation>
    </message>
    <message>
        <source>%1 at %2 baud</source>
        <translation>%1 mit %2 Baud</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <source>a lone \ at the end (write \\ for a backslash)</source>
        <translation>ein einzelnes \ am Ende (\\ für einen Backslash schreiben)</translation>
    </message>
    <message>
        <source>\x needs two hex digits (\x05)</source>
        <translation>\x braucht zwei Hex-Ziffern (\x05)</translation>
    </message>
    <message>
        <source>unknown escape \%1 (use \r \n \t \\ \xNN)</source>
        <translation>unbekanntes Escape \%1 (\r \n \t \\ \xNN verwenden)</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::TableAngleReadout</name>
    <message>
        <source>clock latency %1 ms</source>
        <translation>Uhrlatenz %1 ms</translation>
    </message>
    <message>
        <source>clock latency –</source>
        <translation>Uhrlatenz –</translation>
    </message>
    <message>
        <source>table angle: commanded · %1</source>
        <translation>Tischwinkel: vorgegeben · %1</translation>
    </message>
    <message>
        <source>table angle: measured %1 % · %2</source>
        <translation>Tischwinkel: gemessen %1 % · %2</translation>
    </message>
    <message>
        <source>Rotating samples whose table angle came from the turntable&apos;s position replies: %1 % (fitted through the replies around them: %2 %), %3 replies placed on the gyro clock. The clock model&apos;s latency is how far behind the freshest arrivals a gyro sample typically reaches the computer.</source>
        <translation>Messwerte während der Drehung, deren Tischwinkel aus den Positionsantworten des Drehtischs stammt: %1 % (durch die Antworten um sie herum angepasst: %2 %), %3 Antworten auf die Gyro-Uhr gelegt. Die Latenz des Uhrmodells gibt an, wie weit hinter den frühesten Ankünften ein Gyro-Messwert den Rechner typischerweise erreicht.</translation>
    </message>
</context>
<context>
    <name>northseek::widgets::UiLanguage</name>
    <message>
        <source>System</source>
        <translation>System</translation>
    </message>
</context>
</TS>
