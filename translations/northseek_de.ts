<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>MainWindow</name>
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
        <source>The language changes at the next start.</source>
        <translation>Die Sprache wechselt beim nächsten Start.</translation>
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
        <source>ARW %1 °/√h, bias instability %2 °/h</source>
        <translation>ARW %1 °/√h, Bias-Instabilität %2 °/h</translation>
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
        <source>&lt; %1 (not resolved)</source>
        <translation>&lt; %1 (nicht aufgelöst)</translation>
    </message>
    <message>
        <source>ARW  N = %1 °/√h</source>
        <translation>ARW  N = %1 °/√h</translation>
    </message>
    <message>
        <source>Bias instability  B = %1 °/h</source>
        <translation>Bias-Instabilität  B = %1 °/h</translation>
    </message>
    <message>
        <source>RRW  K = %1 °/h/√h</source>
        <translation>RRW  K = %1 °/h/√h</translation>
    </message>
    <message>
        <source>Quantization  Q = %1 °</source>
        <translation>Quantisierung  Q = %1 °</translation>
    </message>
    <message>
        <source>Rate ramp  R = %1 °/h²</source>
        <translation>Drehratenrampe  R = %1 °/h²</translation>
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
</context>
<context>
    <name>northseek::widgets::RateTimePlot</name>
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
</context>
</TS>
