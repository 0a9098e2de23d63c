<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de" sourcelanguage="en">
<context>
    <name>FaultText</name>
    <message>
        <source>angle outside the prescribed range</source>
        <translation>Winkel außerhalb des verordneten Bereichs</translation>
    </message>
    <message>
        <source>angle outside the machine&apos;s range</source>
        <translation>Winkel außerhalb des Maschinenbereichs</translation>
    </message>
    <message>
        <source>speed above the limit</source>
        <translation>Geschwindigkeit über dem Grenzwert</translation>
    </message>
    <message>
        <source>pressure outside its limits</source>
        <translation>Druck außerhalb seiner Grenzen</translation>
    </message>
    <message>
        <source>sensor reading invalid (not a number)</source>
        <translation>Sensorwert ungültig (keine Zahl)</translation>
    </message>
    <message>
        <source>sensor reading outside its span</source>
        <translation>Sensorwert außerhalb des Messbereichs</translation>
    </message>
    <message>
        <source>pressure not following its command (leak or stuck valve)</source>
        <translation>Druck folgt dem Befehl nicht (Leck oder klemmendes Ventil)</translation>
    </message>
    <message>
        <source>device read error</source>
        <translation>Lesefehler des Geräts</translation>
    </message>
    <message>
        <source>device write error</source>
        <translation>Schreibfehler des Geräts</translation>
    </message>
    <message>
        <source>device too slow (timeout)</source>
        <translation>Gerät zu langsam (Zeitüberschreitung)</translation>
    </message>
    <message>
        <source>control loop overruns</source>
        <translation>Überläufe der Regelschleife</translation>
    </message>
    <message>
        <source>user interface not responding</source>
        <translation>Benutzeroberfläche reagiert nicht</translation>
    </message>
    <message>
        <source>patient stop button</source>
        <translation>Stopptaste des Patienten</translation>
    </message>
    <message>
        <source>emergency stop by the operator</source>
        <translation>NOT-AUS durch den Bediener</translation>
    </message>
    <message>
        <source>pre-start checks failed</source>
        <translation>Prüfungen vor dem Start fehlgeschlagen</translation>
    </message>
    <message>
        <source>angle reading not moving while the motion runs (stuck or slipped sensor, or blocked joint)</source>
        <translation>Winkelmesswert bewegt sich nicht, obwohl die Bewegung läuft (klemmender oder verrutschter Sensor oder blockiertes Gelenk)</translation>
    </message>
    <message>
        <source>the device refused a request (Modbus exception)</source>
        <translation>das Gerät hat eine Anfrage abgelehnt (Modbus-Ausnahme)</translation>
    </message>
    <message>
        <source>no reply from the device in time</source>
        <translation>keine rechtzeitige Antwort des Geräts</translation>
    </message>
    <message>
        <source>connection to the device lost</source>
        <translation>Verbindung zum Gerät verloren</translation>
    </message>
    <message>
        <source>the device reports a fault</source>
        <translation>das Gerät meldet einen Fehler</translation>
    </message>
    <message>
        <source>DAQ card error (Comedi)</source>
        <translation>Fehler der Messkarte (Comedi)</translation>
    </message>
    <message>
        <source>muscles at full pressure but the joint does not move (blocked joint or a stop)</source>
        <translation>Muskeln am vollen Druck, aber das Gelenk bewegt sich nicht (blockiertes Gelenk oder Anschlag)</translation>
    </message>
    <message>
        <source>joint not following the planned motion</source>
        <translation>Gelenk folgt der geplanten Bewegung nicht</translation>
    </message>
</context>
<context>
    <name>SessionReport</name>
    <message>
        <source>session %1 does not exist</source>
        <translation>Sitzung %1 existiert nicht</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <source>SoftCPM session report</source>
        <translation>SoftCPM-Sitzungsbericht</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <source>Page %1</source>
        <translation>Seite %1</translation>
    </message>
    <message>
        <source>Time in motion</source>
        <translation>Zeit in Bewegung</translation>
    </message>
    <message>
        <source>Cycles completed</source>
        <translation>Abgeschlossene Zyklen</translation>
    </message>
    <message>
        <source>Smallest angle</source>
        <translation>Kleinster Winkel</translation>
    </message>
    <message>
        <source>Largest angle</source>
        <translation>Größter Winkel</translation>
    </message>
    <message>
        <source>Range of motion reached</source>
        <translation>Erreichter Bewegungsumfang</translation>
    </message>
    <message>
        <source>Tracking error (RMS)</source>
        <translation>Folgefehler (RMS)</translation>
    </message>
    <message>
        <source>Largest tracking error</source>
        <translation>Größter Folgefehler</translation>
    </message>
    <message>
        <source>Peak load torque</source>
        <translation>Spitzen-Lastmoment</translation>
    </message>
    <message>
        <source>Mean load torque (absolute)</source>
        <translation>Mittleres Lastmoment (Betrag)</translation>
    </message>
    <message>
        <source>Reversals on load</source>
        <translation>Umkehrungen bei Last</translation>
    </message>
    <message>
        <source>Patient stops</source>
        <translation>Patienten-Stopps</translation>
    </message>
    <message>
        <source>Faults</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Samples (1 kHz)</source>
        <translation>Messwerte (1 kHz)</translation>
    </message>
    <message>
        <source>Final state</source>
        <translation>Endzustand</translation>
    </message>
    <message>
        <source>This session had no therapy plan.</source>
        <translation>Diese Sitzung hatte keinen Therapieplan.</translation>
    </message>
    <message>
        <source>range %1 to %2, %3</source>
        <translation>Bereich %1 bis %2, %3</translation>
    </message>
    <message>
        <source>Plan step %1 of %2: %3.</source>
        <translation>Planschritt %1 von %2: %3.</translation>
    </message>
    <message>
        <source>The first session of the plan (its start settings).</source>
        <translation>Die erste Sitzung des Plans (seine Starteinstellungen).</translation>
    </message>
    <message>
        <source>Widened from the range session %1 reached.</source>
        <translation>Erweitert ab dem Bereich, den Sitzung %1 erreicht hat.</translation>
    </message>
    <message>
        <source>The plan&apos;s goal, reached before.</source>
        <translation>Das Ziel des Plans, schon zuvor erreicht.</translation>
    </message>
    <message>
        <source>reverse on load</source>
        <translation>Umkehr bei Last</translation>
    </message>
    <message>
        <source>a patient stop</source>
        <translation>ein Patientenstopp</translation>
    </message>
    <message>
        <source>it did not complete</source>
        <translation>sie wurde nicht abgeschlossen</translation>
    </message>
    <message>
        <source>Held at the settings of session %1 (%2).</source>
        <translation>Auf den Einstellungen von Sitzung %1 gehalten (%2).</translation>
    </message>
    <message>
        <source>The therapist changed the proposal: the session ran %1.</source>
        <translation>Die Therapeutin/der Therapeut hat den Vorschlag geändert: die Sitzung lief mit %1.</translation>
    </message>
    <message>
        <source>The therapist accepted the proposal.</source>
        <translation>Die Therapeutin/der Therapeut hat den Vorschlag übernommen.</translation>
    </message>
    <message>
        <source>Completed as planned.</source>
        <translation>Wie geplant abgeschlossen.</translation>
    </message>
    <message>
        <source>Stopped before the plan was completed.</source>
        <translation>Vor dem Ende des Plans gestoppt.</translation>
    </message>
    <message>
        <source>Interrupted: the program ended while the session was recorded; the record ends with the last samples saved.</source>
        <translation>Unterbrochen: Das Programm endete während der Aufzeichnung; die Aufzeichnung endet mit den zuletzt gespeicherten Messwerten.</translation>
    </message>
    <message>
        <source>Still running when this report was written.</source>
        <translation>Lief noch, als dieser Bericht erstellt wurde.</translation>
    </message>
    <message>
        <source>Aborted at %1 s of session time: %2.</source>
        <translation>Abgebrochen bei %1 s Sitzungszeit: %2.</translation>
    </message>
    <message>
        <source>Measured %1, limit %2.</source>
        <translation>Gemessen %1, Grenzwert %2.</translation>
    </message>
    <message>
        <source>Measured %1.</source>
        <translation>Gemessen %1.</translation>
    </message>
    <message>
        <source>The machine went to the safe state.</source>
        <translation>Die Maschine ging in den sicheren Zustand.</translation>
    </message>
    <message>
        <source>Aborted: the machine went to the safe state (no fault event recorded).</source>
        <translation>Abgebrochen: Die Maschine ging in den sicheren Zustand (kein Fehlerereignis aufgezeichnet).</translation>
    </message>
    <message>
        <source>Patient %1: %2</source>
        <translation>Patient %1: %2</translation>
    </message>
    <message>
        <source>No patient (simulation training)</source>
        <translation>Kein Patient (Simulationstraining)</translation>
    </message>
    <message>
        <source>Session %1, %2</source>
        <translation>Sitzung %1, %2</translation>
    </message>
    <message>
        <source>Session %1, %2, started %3</source>
        <translation>Sitzung %1, %2, begonnen %3</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source> (SIMULATION)</source>
        <translation> (SIMULATION)</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Started (wall clock)</source>
        <translation>Beginn (Uhrzeit)</translation>
    </message>
    <message>
        <source>Ended (wall clock)</source>
        <translation>Ende (Uhrzeit)</translation>
    </message>
    <message>
        <source>Session time (simulated)</source>
        <translation>Sitzungszeit (simuliert)</translation>
    </message>
    <message>
        <source>Wall-clock time</source>
        <translation>Verstrichene Uhrzeit</translation>
    </message>
    <message>
        <source>Duration (wall clock)</source>
        <translation>Dauer (Uhrzeit)</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation>Messwerte</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <source>Program version</source>
        <translation>Programmversion</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>Aktennummer</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>Geburtsdatum</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Gelenk</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <source>Notes: %1</source>
        <translation>Notizen: %1</translation>
    </message>
    <message>
        <source>No patient: a simulation training session.</source>
        <translation>Kein Patient: eine Trainingssitzung in der Simulation.</translation>
    </message>
    <message>
        <source>Prescription</source>
        <translation>Verordnung</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Bewegungsumfang</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 bis %2</translation>
    </message>
    <message>
        <source>Maximum speed</source>
        <translation>Höchstgeschwindigkeit</translation>
    </message>
    <message>
        <source>Session time</source>
        <translation>Sitzungsdauer</translation>
    </message>
    <message>
        <source>Valid from</source>
        <translation>Gültig ab</translation>
    </message>
    <message>
        <source>No prescription on record; the session&apos;s limits: %1 to %2, at most %3.</source>
        <translation>Keine Verordnung gespeichert; Grenzen der Sitzung: %1 bis %2, höchstens %3.</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>Therapieplan</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>Ergebnisse</translation>
    </message>
    <message>
        <source>CPM settings</source>
        <translation>CPM-Einstellungen</translation>
    </message>
    <message>
        <source>Controller %1%2</source>
        <translation>Regler %1%2</translation>
    </message>
    <message>
        <source> (gain set &quot;%1&quot;)</source>
        <translation> (Verstärkungssatz &quot;%1&quot;)</translation>
    </message>
    <message>
        <source>Tracking and pressures</source>
        <translation>Folgeverhalten und Drücke</translation>
    </message>
    <message>
        <source>session time, simulated (s)</source>
        <translation>Sitzungszeit, simuliert (s)</translation>
    </message>
    <message>
        <source>session time (s)</source>
        <translation>Sitzungszeit (s)</translation>
    </message>
    <message>
        <source>Angle and reference</source>
        <translation>Winkel und Sollwert</translation>
    </message>
    <message>
        <source>angle (°)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>measured angle</source>
        <translation>gemessener Winkel</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>Folgefehler</translation>
    </message>
    <message>
        <source>error (°)</source>
        <translation>Fehler (°)</translation>
    </message>
    <message>
        <source>angle - reference</source>
        <translation>Winkel - Sollwert</translation>
    </message>
    <message>
        <source>Muscle pressures</source>
        <translation>Muskeldrücke</translation>
    </message>
    <message>
        <source>pressure (bar)</source>
        <translation>Druck (bar)</translation>
    </message>
    <message>
        <source>muscle A</source>
        <translation>Muskel A</translation>
    </message>
    <message>
        <source>muscle B</source>
        <translation>Muskel B</translation>
    </message>
    <message>
        <source>Events (%1)</source>
        <translation>Ereignisse (%1)</translation>
    </message>
    <message>
        <source>Times are session time from the start, simulated (faster than the wall clock).</source>
        <translation>Zeiten sind Sitzungszeit ab dem Start, simuliert (schneller als die Uhr).</translation>
    </message>
    <message>
        <source>Times are session time from the start.</source>
        <translation>Zeiten sind Sitzungszeit ab dem Start.</translation>
    </message>
    <message>
        <source>time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>event</source>
        <translation>Ereignis</translation>
    </message>
    <message>
        <source>cause</source>
        <translation>Ursache</translation>
    </message>
    <message>
        <source>state</source>
        <translation>Zustand</translation>
    </message>
    <message>
        <source>value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>limit</source>
        <translation>Grenze</translation>
    </message>
    <message>
        <source>ch.</source>
        <translation>Kan.</translation>
    </message>
    <message>
        <source>detail</source>
        <translation>Detail</translation>
    </message>
    <message>
        <source>SoftCPM session %1</source>
        <translation>SoftCPM-Sitzung %1</translation>
    </message>
    <message>
        <source>the PDF report needs a QApplication (Qwt plots are widgets)</source>
        <translation>der PDF-Bericht benötigt eine QApplication (Qwt-Diagramme sind Widgets)</translation>
    </message>
    <message>
        <source>%1: the PDF cannot be started</source>
        <translation>%1: das PDF kann nicht begonnen werden</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message numerus="yes">
        <source>%n session(s) of an earlier run were marked interrupted</source>
        <translation>
            <numerusform>%n Sitzung eines früheren Laufs wurde als unterbrochen markiert</numerusform>
            <numerusform>%n Sitzungen eines früheren Laufs wurden als unterbrochen markiert</numerusform>
        </translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>%1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>the demo session did not start: %1</source>
        <translation>die Demo-Sitzung ist nicht gestartet: %1</translation>
    </message>
    <message>
        <source>SoftCPM control station.</source>
        <translation>SoftCPM-Steuerstation.</translation>
    </message>
    <message>
        <source>location</source>
        <translation>Speicherort</translation>
    </message>
    <message>
        <source>sim, modbus://HOST:PORT or comedi:/dev/comediN (default: the setting device/spec, else sim).</source>
        <translation>sim, modbus://HOST:PORT oder comedi:/dev/comediN (Standard: die Einstellung device/spec, sonst sim).</translation>
    </message>
    <message>
        <source>device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>Device config file with the calibration (default: the setting device/config_path, else %1).</source>
        <translation>Gerätekonfigurationsdatei mit der Kalibrierung (Standard: die Einstellung device/config_path, sonst %1).</translation>
    </message>
    <message>
        <source>file</source>
        <translation>Datei</translation>
    </message>
    <message>
        <source>Virtual time instead of the real-time loop (tests).</source>
        <translation>Virtuelle Zeit statt der Echtzeitschleife (Tests).</translation>
    </message>
    <message>
        <source>Log in as &lt;login&gt; with the password in SOFTCPM_PASSWORD (no login dialog).</source>
        <translation>Als &lt;login&gt; mit dem Passwort aus SOFTCPM_PASSWORD anmelden (kein Anmeldedialog).</translation>
    </message>
    <message>
        <source>login</source>
        <translation>Login</translation>
    </message>
    <message>
        <source>Save the window to &lt;file&gt; after --after-ms and exit.</source>
        <translation>Das Fenster nach --after-ms in &lt;Datei&gt; speichern und beenden.</translation>
    </message>
    <message>
        <source>With --screenshot: wait &lt;ms&gt; (default 4000).</source>
        <translation>Mit --screenshot: &lt;ms&gt; warten (Standard 4000).</translation>
    </message>
    <message>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <source>Demo database and simulated session; save every main screen into &lt;dir&gt; and exit.</source>
        <translation>Demo-Datenbank und simulierte Sitzung; jede Hauptansicht in &lt;Ordner&gt; speichern und beenden.</translation>
    </message>
    <message>
        <source>dir</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <source>cannot create a temporary folder for the demo database</source>
        <translation>für die Demo-Datenbank kann kein temporärer Ordner angelegt werden</translation>
    </message>
    <message>
        <source>SoftCPM — records</source>
        <translation>SoftCPM — Aufzeichnungen</translation>
    </message>
    <message>
        <source>The records database %1 cannot be used: %2</source>
        <translation>Die Aufzeichnungsdatenbank %1 kann nicht verwendet werden: %2</translation>
    </message>
    <message>
        <source>SoftCPM — device</source>
        <translation>SoftCPM — Gerät</translation>
    </message>
    <message>
        <source>cannot create the demo records: %1</source>
        <translation>die Demo-Aufzeichnungen können nicht angelegt werden: %1</translation>
    </message>
    <message>
        <source>cannot create %1</source>
        <translation>%1 kann nicht angelegt werden</translation>
    </message>
    <message>
        <source>--user %1: wrong user name or password (SOFTCPM_PASSWORD)</source>
        <translation>--user %1: falscher Benutzername oder falsches Passwort (SOFTCPM_PASSWORD)</translation>
    </message>
    <message>
        <source>--after-ms needs a number of milliseconds &gt;= 0</source>
        <translation>--after-ms erwartet eine Anzahl Millisekunden &gt;= 0</translation>
    </message>
    <message>
        <source>Records database: an existing SQLite file or postgresql://USER@HOST:PORT/DB, the password from PGPASSWORD, ~/.pgpass or a service file (default: the setting records/location, else %1).</source>
        <translation>Aktendatenbank: eine vorhandene SQLite-Datei oder postgresql://BENUTZER@HOST:PORT/DB, das Passwort aus PGPASSWORD, ~/.pgpass oder einer Service-Datei (Standard: die Einstellung records/location, sonst %1).</translation>
    </message>
    <message>
        <source>Create the SQLite file given with --db when it does not exist (otherwise a missing file is refused).</source>
        <translation>Die mit --db angegebene SQLite-Datei anlegen, wenn es sie nicht gibt (sonst wird eine fehlende Datei abgelehnt).</translation>
    </message>
    <message>
        <source>Updating the records database: %1</source>
        <translation>Die Datenbank der Aufzeichnungen wird aktualisiert: %1</translation>
    </message>
</context>
<context>
    <name>softcpm::AppRigFactory</name>
    <message>
        <source>Unknown simulated patient &apos;%1&apos;.</source>
        <translation>Unbekannter simulierter Patient &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>%1 cannot be read, so the calibration was not saved: %2</source>
        <translation>%1 kann nicht gelesen werden, daher wurde die Kalibrierung nicht gespeichert: %2</translation>
    </message>
    <message>
        <source>Cannot create the folder %1.</source>
        <translation>Der Ordner %1 kann nicht angelegt werden.</translation>
    </message>
    <message>
        <source>%1 is not calibrated: it has no device file (%2). Calibrate angle and both pressures first.</source>
        <translation>%1 ist nicht kalibriert: Es gibt keine Gerätedatei (%2). Kalibrieren Sie zuerst Winkel und beide Drücke.</translation>
    </message>
    <message>
        <source>%1 is not calibrated: %2 has no calibration for %3. Calibrate them first.</source>
        <translation>%1 ist nicht kalibriert: %2 enthält keine Kalibrierung für %3. Kalibrieren Sie diese zuerst.</translation>
    </message>
    <message>
        <source>The device file cannot be read: %1</source>
        <translation>Die Gerätedatei kann nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>No identified model: the device file %1 does not exist yet.</source>
        <translation>Kein identifiziertes Modell: Die Gerätedatei %1 existiert noch nicht.</translation>
    </message>
    <message>
        <source>No identified model is stored in %1 yet.</source>
        <translation>In %1 ist noch kein identifiziertes Modell gespeichert.</translation>
    </message>
    <message>
        <source>No device file is set, so the model cannot be stored.</source>
        <translation>Es ist keine Gerätedatei festgelegt, daher kann das Modell nicht gespeichert werden.</translation>
    </message>
</context>
<context>
    <name>softcpm::AuditPage</name>
    <message>
        <source>&amp;Filter:</source>
        <translation>&amp;Filter:</translation>
    </message>
    <message>
        <source>Any text: a login, a field, a value…</source>
        <translation>Beliebiger Text: Anmeldename, Feld, Wert…</translation>
    </message>
    <message>
        <source>Filter the audit log</source>
        <translation>Änderungsprotokoll filtern</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>&amp;Aktualisieren</translation>
    </message>
    <message>
        <source>Refresh the audit log</source>
        <translation>Änderungsprotokoll aktualisieren</translation>
    </message>
    <message>
        <source>When</source>
        <translation>Wann</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Wer</translation>
    </message>
    <message>
        <source>What</source>
        <translation>Was</translation>
    </message>
    <message>
        <source>Field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <source>Old value</source>
        <translation>Alter Wert</translation>
    </message>
    <message>
        <source>New value</source>
        <translation>Neuer Wert</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Änderungsprotokoll</translation>
    </message>
    <message>
        <source>patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>prescription</source>
        <translation>Verordnung</translation>
    </message>
    <message>
        <source>gains</source>
        <translation>Reglerparameter</translation>
    </message>
    <message>
        <source>calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>user</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <source>preset</source>
        <translation>Vorlage</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>Es ist keine Aktendatenbank geöffnet.</translation>
    </message>
    <message>
        <source>Log in to read the audit log.</source>
        <translation>Bitte anmelden, um das Änderungsprotokoll zu lesen.</translation>
    </message>
    <message>
        <source>%1 #%2</source>
        <translation>%1 #%2</translation>
    </message>
    <message>
        <source>sign-in</source>
        <translation>Anmeldung</translation>
    </message>
    <message>
        <source>therapy plan</source>
        <translation>Therapieplan</translation>
    </message>
    <message>
        <source>plan step</source>
        <translation>Planschritt</translation>
    </message>
    <message>
        <source>gain set</source>
        <translation>Verstärkungssatz</translation>
    </message>
    <message>
        <source>identified model</source>
        <translation>identifiziertes Modell</translation>
    </message>
</context>
<context>
    <name>softcpm::BodePlot</name>
    <message>
        <source>No loop to show: identify the machine or load a model, then tune.</source>
        <translation>Kein Regelkreis anzuzeigen: Identifizieren Sie die Maschine oder laden Sie ein Modell und stimmen Sie dann ab.</translation>
    </message>
    <message>
        <source>%1: phase margin %2 deg at %3 Hz (gain crossover)</source>
        <translation>%1: Phasenreserve %2° bei %3 Hz (Durchtrittsfrequenz)</translation>
    </message>
    <message>
        <source>gain margin %1 dB at %2 Hz (phase crossover)</source>
        <translation>Amplitudenreserve %1 dB bei %2 Hz (Phasendurchgang)</translation>
    </message>
    <message>
        <source>|L| (dB)</source>
        <translation>|L| (dB)</translation>
    </message>
    <message>
        <source>Phase of L (deg)</source>
        <translation>Phase von L (°)</translation>
    </message>
    <message>
        <source>Frequency (Hz)</source>
        <translation>Frequenz (Hz)</translation>
    </message>
    <message>
        <source>Open loop of %1</source>
        <translation>Offener Regelkreis von %1</translation>
    </message>
    <message>
        <source>Open loop (Bode plot)</source>
        <translation>Offener Regelkreis (Bode-Diagramm)</translation>
    </message>
    <message>
        <source>Loop magnitude</source>
        <translation>Betrag des Regelkreises</translation>
    </message>
    <message>
        <source>Loop phase</source>
        <translation>Phase des Regelkreises</translation>
    </message>
    <message>
        <source>magnitude</source>
        <translation>Betrag</translation>
    </message>
    <message>
        <source>phase</source>
        <translation>Phase</translation>
    </message>
    <message>
        <source>PM %1 deg</source>
        <translation>PR %1°</translation>
    </message>
    <message>
        <source>GM %1 dB</source>
        <translation>AR %1 dB</translation>
    </message>
    <message>
        <source>crossover %1 Hz</source>
        <translation>Durchtritt %1 Hz</translation>
    </message>
</context>
<context>
    <name>softcpm::CalibrationWizard</name>
    <message>
        <source>A session is starting: calibration stopped and the device released.</source>
        <translation>Eine Sitzung startet: Kalibrierung beendet und Gerät freigegeben.</translation>
    </message>
    <message>
        <source>Calibration needs the engineer role.</source>
        <translation>Die Kalibrierung erfordert die Rolle Ingenieur.</translation>
    </message>
    <message>
        <source>A session is running: calibrate when it has ended (the device is in use).</source>
        <translation>Eine Sitzung läuft: Kalibrieren Sie nach ihrem Ende (das Gerät ist belegt).</translation>
    </message>
    <message>
        <source>The device cannot be opened: %1</source>
        <translation>Das Gerät kann nicht geöffnet werden: %1</translation>
    </message>
    <message>
        <source>%1 has no raw analog inputs to calibrate.</source>
        <translation>%1 hat keine analogen Roheingänge zum Kalibrieren.</translation>
    </message>
    <message>
        <source>Capturing: keep the channel still...</source>
        <translation>Erfassung: Kanal ruhig halten...</translation>
    </message>
    <message>
        <source>The device gave no raw reading; the capture was abandoned.</source>
        <translation>Das Gerät lieferte keinen Rohwert; die Erfassung wurde abgebrochen.</translation>
    </message>
    <message>
        <source>Captured %1 V (mean of %2 readings, spread %3 V) at %4 %5.</source>
        <translation>%1 V erfasst (Mittel aus %2 Messungen, Streuung %3 V) bei %4 %5.</translation>
    </message>
    <message>
        <source>Device: not open</source>
        <translation>Gerät: nicht geöffnet</translation>
    </message>
    <message>
        <source>Now: %1 V
(%2 %3 with the calibration in use)</source>
        <translation>Aktuell: %1 V
(%2 %3 mit der aktiven Kalibrierung)</translation>
    </message>
    <message>
        <source>&lt;b&gt;Channel:&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;In use:&lt;/b&gt; %2 = %3 × V %4 %5</source>
        <translation>&lt;b&gt;Kanal:&lt;/b&gt; %1&lt;br&gt;&lt;b&gt;Aktiv:&lt;/b&gt; %2 = %3 × V %4 %5</translation>
    </message>
    <message>
        <source>Capture both points first.</source>
        <translation>Erfassen Sie zuerst beide Punkte.</translation>
    </message>
    <message>
        <source>No calibration from these points: %1.</source>
        <translation>Aus diesen Punkten keine Kalibrierung: %1.</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;New:&lt;/b&gt; %1 = %2 × V %3 %4</source>
        <translation>&lt;br&gt;&lt;b&gt;Neu:&lt;/b&gt; %1 = %2 × V %3 %4</translation>
    </message>
    <message>
        <source>&lt;br&gt;At point 1 (%1 V) the old calibration reads %2 %3, the new %4 %3.</source>
        <translation>&lt;br&gt;Bei Punkt 1 (%1 V) ergibt die alte Kalibrierung %2 %3, die neue %4 %3.</translation>
    </message>
    <message>
        <source>Finish saves it to %1 and records the change in the audit log.</source>
        <translation>Beim Abschluss wird sie in %1 gespeichert und die Änderung im Audit-Protokoll vermerkt.</translation>
    </message>
    <message>
        <source>The calibration was not saved: %1</source>
        <translation>Die Kalibrierung wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>The calibration was saved, but the audit log could not be written: %1</source>
        <translation>Die Kalibrierung wurde gespeichert, aber das Audit-Protokoll konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>In use for %1: %2 = %3 × V + %4 (from %5)</source>
        <translation>Aktiv für %1: %2 = %3 × V + %4 (aus %5)</translation>
    </message>
    <message>
        <source>Point %1: bring the joint to a known angle (measure it with a goniometer), type it, keep the joint still and press Capture.</source>
        <translation>Punkt %1: Bringen Sie das Gelenk auf einen bekannten Winkel (mit einem Goniometer messen), geben Sie ihn ein, halten Sie das Gelenk ruhig und drücken Sie „Erfassen“.</translation>
    </message>
    <message>
        <source>Point %1: bring the muscle to a known pressure (read it on a reference gauge), type it and press Capture.</source>
        <translation>Punkt %1: Bringen Sie den Muskel auf einen bekannten Druck (am Referenzmanometer ablesen), geben Sie ihn ein und drücken Sie „Erfassen“.</translation>
    </message>
    <message>
        <source>Known &amp;angle:</source>
        <translation>Bekannter &amp;Winkel:</translation>
    </message>
    <message>
        <source>Known &amp;pressure:</source>
        <translation>Bekannter &amp;Druck:</translation>
    </message>
    <message>
        <source>Known value of point %1</source>
        <translation>Bekannter Wert von Punkt %1</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Choose the channel</source>
        <translation>Kanal wählen</translation>
    </message>
    <message>
        <source>Two-point calibration: the channel is brought to two known values and the raw volts are recorded at each. Take the patient off the machine first.</source>
        <translation>Zweipunktkalibrierung: Der Kanal wird auf zwei bekannte Werte gebracht und jeweils die Rohspannung erfasst. Nehmen Sie zuerst den Patienten von der Maschine.</translation>
    </message>
    <message>
        <source>&amp;Angle (potentiometer)</source>
        <translation>&amp;Winkel (Potentiometer)</translation>
    </message>
    <message>
        <source>Pressure of muscle &amp;a</source>
        <translation>Druck von Muskel &amp;a</translation>
    </message>
    <message>
        <source>Pressure of muscle &amp;b</source>
        <translation>Druck von Muskel &amp;b</translation>
    </message>
    <message>
        <source>Angle channel</source>
        <translation>Winkelkanal</translation>
    </message>
    <message>
        <source>Pressure a channel</source>
        <translation>Druckkanal a</translation>
    </message>
    <message>
        <source>Pressure b channel</source>
        <translation>Druckkanal b</translation>
    </message>
    <message>
        <source>First point</source>
        <translation>Erster Punkt</translation>
    </message>
    <message>
        <source>Second point</source>
        <translation>Zweiter Punkt</translation>
    </message>
    <message>
        <source>&amp;Capture (0.5 s)</source>
        <translation>&amp;Erfassen (0,5 s)</translation>
    </message>
    <message>
        <source>Capture point %1</source>
        <translation>Punkt %1 erfassen</translation>
    </message>
    <message>
        <source>Capture progress</source>
        <translation>Erfassungsfortschritt</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <source>&amp;Hold valve commands</source>
        <translation>Ventilbefehle &amp;halten</translation>
    </message>
    <message>
        <source>Writes these two valve pressures continuously, to move the joint to a new angle or set a muscle pressure. Released when unticked or when the wizard closes.</source>
        <translation>Schreibt diese beiden Ventildrücke fortlaufend, um das Gelenk auf einen neuen Winkel zu bewegen oder einen Muskeldruck einzustellen. Freigegeben beim Abwählen oder beim Schließen des Assistenten.</translation>
    </message>
    <message>
        <source>Hold valve commands</source>
        <translation>Ventilbefehle halten</translation>
    </message>
    <message>
        <source>Valve a:</source>
        <translation>Ventil a:</translation>
    </message>
    <message>
        <source>Valve b:</source>
        <translation>Ventil b:</translation>
    </message>
    <message>
        <source>Valve a command</source>
        <translation>Befehl Ventil a</translation>
    </message>
    <message>
        <source>Valve b command</source>
        <translation>Befehl Ventil b</translation>
    </message>
    <message>
        <source>No calibration from these points: the two raw readings differ by only %1 V; at least %2 V are needed for an accurate line. Move the channel further between the points.</source>
        <translation>Aus diesen Punkten keine Kalibrierung: Die beiden Rohwerte unterscheiden sich nur um %1 V; für eine genaue Gerade sind mindestens %2 V nötig. Bewegen Sie den Kanal zwischen den Punkten weiter.</translation>
    </message>
    <message>
        <source>Safety stop during calibration: %1 (value %2, limit %3). The valves are in the safe state; check the machine, then open the wizard again.</source>
        <translation>Sicherheitsstopp während der Kalibrierung: %1 (Wert %2, Grenze %3). Die Ventile sind im sicheren Zustand; prüfen Sie die Maschine und öffnen Sie den Assistenten dann erneut.</translation>
    </message>
</context>
<context>
    <name>softcpm::CommissioningPage</name>
    <message>
        <source>Load an identified model</source>
        <translation>Identifiziertes Modell laden</translation>
    </message>
    <message>
        <source>Identified model or device file (*.json)</source>
        <translation>Identifiziertes Modell oder Gerätedatei (*.json)</translation>
    </message>
    <message>
        <source>Using the model stored for this machine.</source>
        <translation>Das für diese Maschine gespeicherte Modell wird verwendet.</translation>
    </message>
    <message>
        <source>Choose a tuned controller in the table first.</source>
        <translation>Wählen Sie zuerst einen abgestimmten Regler in der Tabelle.</translation>
    </message>
    <message>
        <source>Choose a gain set in the table first.</source>
        <translation>Wählen Sie zuerst einen Verstärkungssatz in der Tabelle.</translation>
    </message>
    <message>
        <source>Tuning needs the engineer role.</source>
        <translation>Das Abstimmen erfordert die Rolle Techniker.</translation>
    </message>
    <message>
        <source>A tuning is already running.</source>
        <translation>Eine Abstimmung läuft bereits.</translation>
    </message>
    <message>
        <source>No identified model: identify the machine or load a model file first.</source>
        <translation>Kein identifiziertes Modell: Identifizieren Sie zuerst die Maschine oder laden Sie eine Modelldatei.</translation>
    </message>
    <message>
        <source>Tuning the ASTFC, PID and FSMC on the identified model...</source>
        <translation>ASTFC, PID und FSMC werden am identifizierten Modell abgestimmt …</translation>
    </message>
    <message>
        <source>Tuning cancelled; nothing changed.</source>
        <translation>Abstimmung abgebrochen; nichts geändert.</translation>
    </message>
    <message>
        <source>Tuning refused: %1</source>
        <translation>Abstimmung abgelehnt: %1</translation>
    </message>
    <message>
        <source>Tuned for a phase margin of at least %1 deg and a gain margin of at least %2 dB. Choose a controller to see its loop, then save it as a gain set.</source>
        <translation>Abgestimmt auf eine Phasenreserve von mindestens %1° und eine Amplitudenreserve von mindestens %2 dB. Wählen Sie einen Regler, um seinen Regelkreis zu sehen, und speichern Sie ihn dann als Verstärkungssatz.</translation>
    </message>
    <message>
        <source>Saving gain sets needs the engineer role.</source>
        <translation>Das Speichern von Verstärkungssätzen erfordert die Rolle Techniker.</translation>
    </message>
    <message>
        <source>No records database: gain sets cannot be saved.</source>
        <translation>Keine Datenbank: Verstärkungssätze können nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>Gain set name: 1 to 100 characters.</source>
        <translation>Name des Verstärkungssatzes: 1 bis 100 Zeichen.</translation>
    </message>
    <message>
        <source>Nothing tuned for %1: tune first.</source>
        <translation>Für %1 ist nichts abgestimmt: Zuerst abstimmen.</translation>
    </message>
    <message>
        <source>Gain set not saved: %1</source>
        <translation>Verstärkungssatz nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Gain set &quot;%1&quot; saved for %2 with its predicted margins (phase %3 deg, gain %4 dB).</source>
        <translation>Verstärkungssatz „%1“ für %2 mit seinen vorhergesagten Reserven gespeichert (Phase %3°, Amplitude %4 dB).</translation>
    </message>
    <message>
        <source>Changing gains needs the engineer role.</source>
        <translation>Das Ändern von Verstärkungen erfordert die Rolle Techniker.</translation>
    </message>
    <message>
        <source>Cannot read the gain sets: %1</source>
        <translation>Die Verstärkungssätze können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>There is no %1 gain set &quot;%2&quot;.</source>
        <translation>Es gibt keinen %1-Verstärkungssatz „%2“.</translation>
    </message>
    <message>
        <source>Not applied: the audit log could not be written: %1</source>
        <translation>Nicht angewendet: Das Audit-Protokoll konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>The next session uses the %1 controller with gain set &quot;%2&quot;.</source>
        <translation>Die nächste Sitzung verwendet den %1-Regler mit dem Verstärkungssatz „%2“.</translation>
    </message>
    <message>
        <source>Identification needs the engineer role.</source>
        <translation>Die Identifikation erfordert die Rolle Techniker.</translation>
    </message>
    <message>
        <source>Model not loaded: %1</source>
        <translation>Modell nicht geladen: %1</translation>
    </message>
    <message>
        <source>Model loaded from %1 (for tuning and what-if; the machine&apos;s stored model is unchanged).</source>
        <translation>Modell aus %1 geladen (für Abstimmung und Was-wäre-wenn; das gespeicherte Modell der Maschine bleibt unverändert).</translation>
    </message>
    <message>
        <source>No identified model. %1</source>
        <translation>Kein identifiziertes Modell. %1</translation>
    </message>
    <message>
        <source>Valve time constant %1 +/- %2 ms, dead time %3 +/- %4 ms (VAF %5 %)&lt;br&gt;Control gain b %6 +/- %7 deg/s^2/bar (VAF %8 %)&lt;br&gt;Holding map VAF %9 %, friction %10 bar&lt;br&gt;&lt;i&gt;From %11&lt;/i&gt;</source>
        <translation>Ventilzeitkonstante %1 ± %2 ms, Totzeit %3 ± %4 ms (VAF %5 %)&lt;br&gt;Stellverstärkung b %6 ± %7 °/s²/bar (VAF %8 %)&lt;br&gt;Haltekennlinie VAF %9 %, Reibung %10 bar&lt;br&gt;&lt;i&gt;Aus %11&lt;/i&gt;</translation>
    </message>
    <message>
        <source>not tuned</source>
        <translation>nicht abgestimmt</translation>
    </message>
    <message>
        <source>Model and tuning</source>
        <translation>Modell und Abstimmung</translation>
    </message>
    <message>
        <source>Gain sets</source>
        <translation>Verstärkungssätze</translation>
    </message>
    <message>
        <source>What-if</source>
        <translation>Was-wäre-wenn</translation>
    </message>
    <message>
        <source>Identified model of this machine</source>
        <translation>Identifiziertes Modell dieser Maschine</translation>
    </message>
    <message>
        <source>&amp;Identify the machine...</source>
        <translation>Maschine &amp;identifizieren …</translation>
    </message>
    <message>
        <source>Runs the identification (about a minute, no patient attached) and stores the model in the machine&apos;s device file.</source>
        <translation>Führt die Identifikation aus (etwa eine Minute, kein Patient angeschlossen) und speichert das Modell in der Gerätedatei der Maschine.</translation>
    </message>
    <message>
        <source>Load model &amp;file...</source>
        <translation>Modell&amp;datei laden …</translation>
    </message>
    <message>
        <source>A model.json from softcpm-cli identify, or another machine&apos;s device file.</source>
        <translation>Eine model.json von softcpm-cli identify oder die Gerätedatei einer anderen Maschine.</translation>
    </message>
    <message>
        <source>Use &amp;stored model</source>
        <translation>&amp;Gespeichertes Modell verwenden</translation>
    </message>
    <message>
        <source>Tuning with margins</source>
        <translation>Abstimmung mit Reserven</translation>
    </message>
    <message>
        <source>&amp;Phase margin at least:</source>
        <translation>&amp;Phasenreserve mindestens:</translation>
    </message>
    <message>
        <source>&amp;Gain margin at least:</source>
        <translation>&amp;Amplitudenreserve mindestens:</translation>
    </message>
    <message>
        <source>Motion &amp;period:</source>
        <translation>Bewegungs&amp;periode:</translation>
    </message>
    <message>
        <source>Period of the motion the ASTFC&apos;s Fourier terms learn; it sets how many harmonics stay below a fifth of the crossover.</source>
        <translation>Periode der Bewegung, die die Fourier-Terme des ASTFC lernen; sie bestimmt, wie viele Harmonische unter einem Fünftel der Durchtrittsfrequenz bleiben.</translation>
    </message>
    <message>
        <source>&amp;Tune</source>
        <translation>&amp;Abstimmen</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>Abbre&amp;chen</translation>
    </message>
    <message>
        <source>Tuning progress</source>
        <translation>Fortschritt der Abstimmung</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Phase margin (deg)</source>
        <translation>Phasenreserve (°)</translation>
    </message>
    <message>
        <source>Gain margin (dB)</source>
        <translation>Amplitudenreserve (dB)</translation>
    </message>
    <message>
        <source>Crossover (Hz)</source>
        <translation>Durchtritt (Hz)</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Tuned gains</source>
        <translation>Abgestimmte Verstärkungen</translation>
    </message>
    <message>
        <source>Gain set &amp;name:</source>
        <translation>&amp;Name des Verstärkungssatzes:</translation>
    </message>
    <message>
        <source>1 to 100 characters</source>
        <translation>1 bis 100 Zeichen</translation>
    </message>
    <message>
        <source>Save as gain &amp;set</source>
        <translation>Als Verstärkungs&amp;satz speichern</translation>
    </message>
    <message>
        <source>Saves the chosen controller&apos;s tuned gains with their predicted margins in the records (audited).</source>
        <translation>Speichert die abgestimmten Verstärkungen des gewählten Reglers mit ihren vorhergesagten Reserven in der Datenbank (protokolliert).</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>Gespeichert</translation>
    </message>
    <message>
        <source>Saved gain sets</source>
        <translation>Gespeicherte Verstärkungssätze</translation>
    </message>
    <message>
        <source>&amp;Use for next session</source>
        <translation>Für nächste Sitzung &amp;verwenden</translation>
    </message>
    <message>
        <source>The next session starts with the chosen set (recorded in the audit log). A set saved by hand has no predicted margins: it is checked on the identified model first. Replay it on the What-if tab before using it.</source>
        <translation>Die nächste Sitzung beginnt mit dem gewählten Satz (im Audit-Protokoll festgehalten). Ein von Hand gespeicherter Satz hat keine vorhergesagten Reserven: Er wird zuerst am identifizierten Modell geprüft. Spielen Sie ihn vor der Verwendung auf der Registerkarte Was-wäre-wenn ab.</translation>
    </message>
    <message>
        <source>Commissioning status</source>
        <translation>Status der Inbetriebnahme</translation>
    </message>
</context>
<context>
    <name>softcpm::ControllerInternalsView</name>
    <message>
        <source>SATURATED</source>
        <translation>GESÄTTIGT</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>Session state:</source>
        <translation>Sitzungszustand:</translation>
    </message>
    <message>
        <source>Sliding variable s:</source>
        <translation>Gleitvariable s:</translation>
    </message>
    <message>
        <source>Boundary layer φ:</source>
        <translation>Grenzschicht φ:</translation>
    </message>
    <message>
        <source>s/φ:</source>
        <translation>s/φ:</translation>
    </message>
    <message>
        <source>Fourier estimate f̂:</source>
        <translation>Fourier-Schätzung f̂:</translation>
    </message>
    <message>
        <source>Fuzzy term Cᵀξ:</source>
        <translation>Fuzzy-Term Cᵀξ:</translation>
    </message>
    <message>
        <source>Robust term η·sat(s/φ):</source>
        <translation>Robuster Term η·sat(s/φ):</translation>
    </message>
    <message>
        <source>Valve saturation:</source>
        <translation>Ventilsättigung:</translation>
    </message>
    <message>
        <source>The controller is not driving the joint now (no session, checks, pause or safe stop): its internals read zero.</source>
        <translation>Der Regler steuert das Gelenk gerade nicht (keine Sitzung, Prüfungen, Pause oder Sicherheitsstopp): Seine internen Größen sind null.</translation>
    </message>
    <message>
        <source>Fuzzy activations ξ(s) and consequents C</source>
        <translation>Fuzzy-Aktivierungen ξ(s) und Konklusionen C</translation>
    </message>
    <message>
        <source>fuzzy set</source>
        <translation>Fuzzy-Menge</translation>
    </message>
    <message>
        <source>activation ξ (1)</source>
        <translation>Aktivierung ξ (1)</translation>
    </message>
    <message>
        <source>consequent C (deg/s²)</source>
        <translation>Konklusion C (deg/s²)</translation>
    </message>
    <message>
        <source>Fuzzy activations and consequents</source>
        <translation>Fuzzy-Aktivierungen und Konklusionen</translation>
    </message>
    <message>
        <source>activation ξ</source>
        <translation>Aktivierung ξ</translation>
    </message>
    <message>
        <source>consequent C</source>
        <translation>Konklusion C</translation>
    </message>
</context>
<context>
    <name>softcpm::DeviceSpec</name>
    <message>
        <source>Device &quot;%1&quot;: [%2] is not an IPv6 address.</source>
        <translation>Gerät &quot;%1&quot;: [%2] ist keine IPv6-Adresse.</translation>
    </message>
    <message>
        <source>Device: the Modbus port must be between 1 and 65535 (got %1).</source>
        <translation>Gerät: Der Modbus-Port muss zwischen 1 und 65535 liegen (angegeben: %1).</translation>
    </message>
    <message>
        <source>Device &quot;%1&quot;: use sim, sim-realtime, modbus://HOST:PORT (HOST a name, an IPv4 address or an IPv6 address in brackets such as [::1]; PORT 1 to 65535) or comedi:/dev/comediN.</source>
        <translation>Gerät &quot;%1&quot;: verwenden Sie sim, sim-realtime, modbus://HOST:PORT (HOST ein Name, eine IPv4-Adresse oder eine IPv6-Adresse in Klammern wie [::1]; PORT 1 bis 65535) oder comedi:/dev/comediN.</translation>
    </message>
</context>
<context>
    <name>softcpm::IdentificationWizard</name>
    <message>
        <source>Holding angles: &quot;%1&quot; is not a number (give 3 to 9 ascending angles in deg, e.g. -15, 0, 15).</source>
        <translation>Haltewinkel: „%1“ ist keine Zahl (geben Sie 3 bis 9 aufsteigende Winkel in Grad an, z. B. -15, 0, 15).</translation>
    </message>
    <message>
        <source>Refused: %1.</source>
        <translation>Abgelehnt: %1.</translation>
    </message>
    <message>
        <source>Identification needs the engineer role.</source>
        <translation>Die Identifikation erfordert die Rolle Techniker.</translation>
    </message>
    <message>
        <source>A session is running: identification needs the machine. Stop the session first.</source>
        <translation>Eine Sitzung läuft: Die Identifikation benötigt die Maschine. Beenden Sie zuerst die Sitzung.</translation>
    </message>
    <message>
        <source>Confirm that no patient is attached to the machine.</source>
        <translation>Bestätigen Sie, dass kein Patient an der Maschine angeschlossen ist.</translation>
    </message>
    <message>
        <source>Identifying: the joint moves between the holding angles with a small excitation; the supervisor watches every tick.</source>
        <translation>Identifikation läuft: Das Gelenk bewegt sich mit kleiner Anregung zwischen den Haltewinkeln; die Überwachung prüft jeden Takt.</translation>
    </message>
    <message>
        <source>Cancelling: the session stops and ramps down to the safe state...</source>
        <translation>Abbruch: Die Sitzung stoppt und fährt in den sicheren Zustand herunter …</translation>
    </message>
    <message>
        <source>The identification could not start: %1. Nothing was stored.</source>
        <translation>Die Identifikation konnte nicht starten: %1. Nichts wurde gespeichert.</translation>
    </message>
    <message>
        <source>Identified in %1 s of machine time. Next shows the fits.</source>
        <translation>In %1 s Maschinenzeit identifiziert. Weiter zeigt die Anpassungen.</translation>
    </message>
    <message>
        <source>The run completed but a fit is below its quality: %1. Next shows the fits; nothing will be stored.</source>
        <translation>Der Lauf ist abgeschlossen, aber eine Anpassung liegt unter ihrer Güte: %1. Weiter zeigt die Anpassungen; nichts wird gespeichert.</translation>
    </message>
    <message>
        <source>Stopped by a fault: %1</source>
        <translation>Durch einen Fehler gestoppt: %1</translation>
    </message>
    <message>
        <source>Cancelled: the session stopped and ramped down to the safe state. Nothing was stored.</source>
        <translation>Abgebrochen: Die Sitzung wurde gestoppt und in den sicheren Zustand heruntergefahren. Nichts wurde gespeichert.</translation>
    </message>
    <message>
        <source>Valve time constant (ms)</source>
        <translation>Ventilzeitkonstante (ms)</translation>
    </message>
    <message>
        <source>Valve dead time (ms)</source>
        <translation>Ventiltotzeit (ms)</translation>
    </message>
    <message>
        <source>Control gain b (deg/s^2/bar)</source>
        <translation>Stellverstärkung b (°/s²/bar)</translation>
    </message>
    <message>
        <source>Holding dp at 0 deg (bar)</source>
        <translation>Halte-dp bei 0° (bar)</translation>
    </message>
    <message>
        <source>Stiffness at 0 deg (bar/deg)</source>
        <translation>Steifigkeit bei 0° (bar/°)</translation>
    </message>
    <message>
        <source>Friction (bar of dp)</source>
        <translation>Reibung (bar dp)</translation>
    </message>
    <message>
        <source>Nothing stored: %1</source>
        <translation>Nichts gespeichert: %1</translation>
    </message>
    <message>
        <source>Nothing stored: no identification has run.</source>
        <translation>Nichts gespeichert: Es wurde keine Identifikation ausgeführt.</translation>
    </message>
    <message>
        <source>Storing the model needs the engineer role.</source>
        <translation>Das Speichern des Modells erfordert die Rolle Techniker.</translation>
    </message>
    <message>
        <source>Not stored: the audit log could not be written: %1</source>
        <translation>Nicht gespeichert: Das Audit-Protokoll konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>Not stored: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Model stored in %1.</source>
        <translation>Modell in %1 gespeichert.</translation>
    </message>
    <message>
        <source>Identify the machine</source>
        <translation>Maschine identifizieren</translation>
    </message>
    <message>
        <source>Before the identification</source>
        <translation>Vor der Identifikation</translation>
    </message>
    <message>
        <source>The identification moves the joint between holding angles with a small pressure excitation and a slow sweep, for about a minute of machine time, under the safety supervisor (machine range +/- %1 deg, pressures, speed). No patient may be attached: the excitation is not a therapy motion. The result is stored for this machine (%2) only when every fit meets its quality.</source>
        <translation>Die Identifikation bewegt das Gelenk mit einer kleinen Druckanregung und einem langsamen Durchlauf zwischen Haltewinkeln, etwa eine Minute Maschinenzeit lang, unter der Sicherheitsüberwachung (Maschinenbereich ± %1°, Drücke, Geschwindigkeit). Es darf kein Patient angeschlossen sein: Die Anregung ist keine Therapiebewegung. Das Ergebnis wird für diese Maschine (%2) nur gespeichert, wenn jede Anpassung ihre Güte erreicht.</translation>
    </message>
    <message>
        <source>&amp;Holding angles (deg):</source>
        <translation>&amp;Haltewinkel (°):</translation>
    </message>
    <message>
        <source>&amp;No patient is attached to the machine</source>
        <translation>&amp;Kein Patient ist an der Maschine angeschlossen</translation>
    </message>
    <message>
        <source>Identification running</source>
        <translation>Identifikation läuft</translation>
    </message>
    <message>
        <source>Cancel stops the session and ramps the joint down to the safe state; nothing is stored.</source>
        <translation>Abbrechen stoppt die Sitzung und fährt das Gelenk in den sicheren Zustand herunter; nichts wird gespeichert.</translation>
    </message>
    <message>
        <source>&amp;Cancel run</source>
        <translation>Lauf abbre&amp;chen</translation>
    </message>
    <message>
        <source>Identification progress</source>
        <translation>Fortschritt der Identifikation</translation>
    </message>
    <message>
        <source>Fit results</source>
        <translation>Ergebnisse der Anpassung</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Uncertainty (1 s.e.)</source>
        <translation>Unsicherheit (1 Standardfehler)</translation>
    </message>
    <message>
        <source>VAF on held-out data (%)</source>
        <translation>VAF auf zurückgehaltenen Daten (%)</translation>
    </message>
    <message>
        <source>Required VAF (%)</source>
        <translation>Geforderte VAF (%)</translation>
    </message>
    <message>
        <source>Every fit meets its quality. Finish stores the model in the device file of this machine (audited).</source>
        <translation>Jede Anpassung erreicht ihre Güte. Fertigstellen speichert das Modell in der Gerätedatei dieser Maschine (protokolliert).</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <source>&amp;Store model</source>
        <translation>Modell &amp;speichern</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>&amp;Schließen</translation>
    </message>
    <message>
        <source>Valve: pressure of muscle a</source>
        <translation>Ventil: Druck von Muskel a</translation>
    </message>
    <message>
        <source>bar</source>
        <translation>bar</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>gemessen</translation>
    </message>
    <message>
        <source>model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>held out</source>
        <translation>zurückgehalten</translation>
    </message>
    <message>
        <source>Joint: acceleration while sliding</source>
        <translation>Gelenk: Beschleunigung beim Gleiten</translation>
    </message>
    <message>
        <source>deg/s^2</source>
        <translation>°/s²</translation>
    </message>
</context>
<context>
    <name>softcpm::LivePlot</name>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
</context>
<context>
    <name>softcpm::LoginDialog</name>
    <message>
        <source>SoftCPM — create the first administrator</source>
        <translation>SoftCPM — ersten Administrator anlegen</translation>
    </message>
    <message>
        <source>SoftCPM — log in</source>
        <translation>SoftCPM — Anmelden</translation>
    </message>
    <message>
        <source>This database has no users yet. Create the first administrator; they can then add therapists and engineers.</source>
        <translation>Diese Datenbank hat noch keine Benutzer. Legen Sie den ersten Administrator an; dieser kann dann Therapeuten und Ingenieure hinzufügen.</translation>
    </message>
    <message>
        <source>Log in with your user name and password.</source>
        <translation>Melden Sie sich mit Benutzername und Passwort an.</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;Benutzername:</translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation>&amp;Vollständiger Name:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>&amp;Repeat password:</source>
        <translation>Passwort &amp;wiederholen:</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>Benutzername</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>Vollständiger Name</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>Repeat password</source>
        <translation>Passwort wiederholen</translation>
    </message>
    <message>
        <source>at least 8 characters</source>
        <translation>mindestens 8 Zeichen</translation>
    </message>
    <message>
        <source>&amp;Create administrator</source>
        <translation>Administrator &amp;anlegen</translation>
    </message>
    <message>
        <source>&amp;Log in</source>
        <translation>&amp;Anmelden</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>User name: enter your user name.</source>
        <translation>Benutzername: Geben Sie Ihren Benutzernamen ein.</translation>
    </message>
    <message>
        <source>Full name: enter 1 to 200 characters.</source>
        <translation>Vollständiger Name: Geben Sie 1 bis 200 Zeichen ein.</translation>
    </message>
    <message>
        <source>Password: at least 8 characters.</source>
        <translation>Passwort: mindestens 8 Zeichen.</translation>
    </message>
    <message>
        <source>Repeat password: the two passwords differ.</source>
        <translation>Passwort wiederholen: Die beiden Passwörter stimmen nicht überein.</translation>
    </message>
    <message>
        <source>Wrong user name or password.</source>
        <translation>Falscher Benutzername oder falsches Passwort.</translation>
    </message>
    <message>
        <source>Wait %1 s</source>
        <translation>%1 s warten</translation>
    </message>
</context>
<context>
    <name>softcpm::MainWindow</name>
    <message>
        <source>Simulation mode</source>
        <translation>Simulationsmodus</translation>
    </message>
    <message>
        <source>The joint is simulated; no machine and no patient are connected.</source>
        <translation>Das Gelenk wird simuliert; weder Maschine noch Patient sind angeschlossen.</translation>
    </message>
    <message>
        <source>Session state</source>
        <translation>Sitzungszustand</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>SoftCPM — SIMULATION</source>
        <translation>SoftCPM — SIMULATION</translation>
    </message>
    <message>
        <source>SoftCPM — %1</source>
        <translation>SoftCPM — %1</translation>
    </message>
    <message>
        <source>Checks</source>
        <translation>Prüfungen</translation>
    </message>
    <message>
        <source>Approach</source>
        <translation>Anfahrt</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <source>Finishing</source>
        <translation>Abschluss</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>SAFE STOP</source>
        <translation>SICHERHEITSSTOPP</translation>
    </message>
    <message>
        <source>Preparing the device…</source>
        <translation>Gerät wird vorbereitet…</translation>
    </message>
    <message>
        <source>Session started.</source>
        <translation>Sitzung gestartet.</translation>
    </message>
    <message>
        <source>Session started. Note: %1</source>
        <translation>Sitzung gestartet. Hinweis: %1</translation>
    </message>
    <message>
        <source>The session could not start: %1</source>
        <translation>Die Sitzung konnte nicht starten: %1</translation>
    </message>
    <message>
        <source>Recording failed</source>
        <translation>Aufzeichnung fehlgeschlagen</translation>
    </message>
    <message>
        <source>Recording failed: %1. The session was put in its safe state.</source>
        <translation>Aufzeichnung fehlgeschlagen: %1. Die Sitzung wurde in den sicheren Zustand versetzt.</translation>
    </message>
    <message>
        <source>Session completed.</source>
        <translation>Sitzung abgeschlossen.</translation>
    </message>
    <message>
        <source>Session stopped before the end of its profile.</source>
        <translation>Sitzung vor dem Ende ihres Profils beendet.</translation>
    </message>
    <message>
        <source>Session aborted after a safe stop.</source>
        <translation>Sitzung nach einem Sicherheitsstopp abgebrochen.</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>&amp;Sitzung</translation>
    </message>
    <message>
        <source>&amp;Engineering</source>
        <translation>&amp;Technik</translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation>&amp;Patienten</translation>
    </message>
    <message>
        <source>SIMULATION — no machine and no patient are connected</source>
        <translation>SIMULATION — weder Maschine noch Patient angeschlossen</translation>
    </message>
    <message>
        <source>EMERGENCY STOP  (Esc)</source>
        <translation>NOT-AUS  (Esc)</translation>
    </message>
    <message>
        <source>Emergency stop</source>
        <translation>NOT-AUS</translation>
    </message>
    <message>
        <source>Stops the machine at once and holds the joint where it is. Shortcuts: Escape, or Ctrl+Space from any dialog.</source>
        <translation>Stoppt die Maschine sofort und hält das Gelenk in seiner Position. Tastenkürzel: Escape oder Ctrl+Space aus jedem Dialog.</translation>
    </message>
    <message>
        <source>Stop at once, holding the joint (Esc; Ctrl+Space also in dialogs)</source>
        <translation>Sofort stoppen, Gelenk halten (Esc; Ctrl+Space auch in Dialogen)</translation>
    </message>
    <message>
        <source>Stop (F8)</source>
        <translation>Stopp (F8)</translation>
    </message>
    <message>
        <source>Stop session</source>
        <translation>Sitzung beenden</translation>
    </message>
    <message>
        <source>Finish the session in order: back to rest, pressures down (F8)</source>
        <translation>Sitzung geordnet beenden: zurück in Ruhelage, Drücke ablassen (F8)</translation>
    </message>
    <message>
        <source>&amp;Acknowledge</source>
        <translation>&amp;Quittieren</translation>
    </message>
    <message>
        <source>Acknowledge safe stop</source>
        <translation>Sicherheitsstopp quittieren</translation>
    </message>
    <message>
        <source>Confirm the safe stop and return to Idle</source>
        <translation>Sicherheitsstopp bestätigen und zu „Bereit“ zurückkehren</translation>
    </message>
    <message>
        <source>Pause or resume</source>
        <translation>Pausieren oder fortsetzen</translation>
    </message>
    <message>
        <source>Hold the motion where it is, or continue it (F6)</source>
        <translation>Bewegung an der aktuellen Stelle anhalten oder fortsetzen (F6)</translation>
    </message>
    <message>
        <source>Language, records, device and security settings</source>
        <translation>Einstellungen für Sprache, Aufzeichnungen, Gerät und Sicherheit</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>&amp;Kalibrieren…</translation>
    </message>
    <message>
        <source>Two-point calibration of the angle and pressure channels</source>
        <translation>Zweipunktkalibrierung der Winkel- und Druckkanäle</translation>
    </message>
    <message>
        <source>Log &amp;off</source>
        <translation>A&amp;bmelden</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Log off</source>
        <translation>Abmelden</translation>
    </message>
    <message>
        <source>Log off (Ctrl+L)</source>
        <translation>Abmelden (Ctrl+L)</translation>
    </message>
    <message>
        <source>Nobody is logged in. Log in to set up and run sessions.</source>
        <translation>Niemand ist angemeldet. Melden Sie sich an, um Sitzungen einzurichten und durchzuführen.</translation>
    </message>
    <message>
        <source>&amp;Log in…</source>
        <translation>&amp;Anmelden…</translation>
    </message>
    <message>
        <source>Log in</source>
        <translation>Anmelden</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Event</source>
        <translation>Ereignis</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>Detail</translation>
    </message>
    <message>
        <source>Safety events of this session</source>
        <translation>Sicherheitsereignisse dieser Sitzung</translation>
    </message>
    <message>
        <source>Pages</source>
        <translation>Seiten</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>Connection health</source>
        <translation>Verbindungszustand</translation>
    </message>
    <message>
        <source>Loop rate</source>
        <translation>Schleifenrate</translation>
    </message>
    <message>
        <source>Latency p99</source>
        <translation>Latenz p99</translation>
    </message>
    <message>
        <source>Overruns</source>
        <translation>Überläufe</translation>
    </message>
    <message>
        <source>Logged-in user</source>
        <translation>Angemeldeter Benutzer</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Meldung</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Not logged in</source>
        <translation>Nicht angemeldet</translation>
    </message>
    <message>
        <source>The emergency stop could not be queued: the engine is not running.</source>
        <translation>Der NOT-AUS konnte nicht eingereiht werden: Der Steuerungskern läuft nicht.</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: the joint is held where it is. Acknowledge to continue.</source>
        <translation>NOT-AUS: Das Gelenk wird in seiner Position gehalten. Zum Fortfahren quittieren.</translation>
    </message>
    <message>
        <source>Safe stop acknowledged.</source>
        <translation>Sicherheitsstopp quittiert.</translation>
    </message>
    <message>
        <source>Calibration needs the machine: stop the session first.</source>
        <translation>Die Kalibrierung braucht die Maschine: Beenden Sie zuerst die Sitzung.</translation>
    </message>
    <message>
        <source>No records database is open: nobody can log in.</source>
        <translation>Keine Aufzeichnungsdatenbank geöffnet: Niemand kann sich anmelden.</translation>
    </message>
    <message>
        <source>A session is running: stop it before logging off.</source>
        <translation>Eine Sitzung läuft: Beenden Sie sie vor dem Abmelden.</translation>
    </message>
    <message>
        <source>Logged off.</source>
        <translation>Abgemeldet.</translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation>Vorbereitung…</translation>
    </message>
    <message>
        <source>State: %1</source>
        <translation>Zustand: %1</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>Gerät: %1</translation>
    </message>
    <message>
        <source>Connection: —</source>
        <translation>Verbindung: —</translation>
    </message>
    <message>
        <source>Loop: —</source>
        <translation>Schleife: —</translation>
    </message>
    <message>
        <source>Latency p99: —</source>
        <translation>Latenz p99: —</translation>
    </message>
    <message>
        <source>Overruns: —</source>
        <translation>Überläufe: —</translation>
    </message>
    <message>
        <source>Connection: OK</source>
        <translation>Verbindung: OK</translation>
    </message>
    <message>
        <source>Connection: %1 read errors, %2 write errors</source>
        <translation>Verbindung: %1 Lesefehler, %2 Schreibfehler</translation>
    </message>
    <message>
        <source>Loop: %1 ticks/s</source>
        <translation>Schleife: %1 Takte/s</translation>
    </message>
    <message>
        <source>Latency p99: %1 µs</source>
        <translation>Latenz p99: %1 µs</translation>
    </message>
    <message>
        <source>Overruns: %1</source>
        <translation>Überläufe: %1</translation>
    </message>
    <message>
        <source>Fault</source>
        <translation>Störung</translation>
    </message>
    <message>
        <source> (value %1, limit %2)</source>
        <translation> (Wert %1, Grenze %2)</translation>
    </message>
    <message>
        <source>Acknowledged</source>
        <translation>Quittiert</translation>
    </message>
    <message>
        <source>Resumed</source>
        <translation>Fortgesetzt</translation>
    </message>
    <message>
        <source>Patient stop</source>
        <translation>Patientenstopp</translation>
    </message>
    <message>
        <source>the patient pressed the stop button</source>
        <translation>der Patient hat den Stopptaster gedrückt</translation>
    </message>
    <message>
        <source>Reverse on load</source>
        <translation>Umkehr bei Last</translation>
    </message>
    <message>
        <source>resisting torque %1 N·m</source>
        <translation>Gegenmoment %1 N·m</translation>
    </message>
    <message>
        <source>Comfort zone</source>
        <translation>Komfortzone</translation>
    </message>
    <message>
        <source>range narrowed for the next cycles</source>
        <translation>Bereich für die nächsten Zyklen verkleinert</translation>
    </message>
    <message>
        <source>Parameter changed</source>
        <translation>Parameter geändert</translation>
    </message>
    <message>
        <source>session settings</source>
        <translation>Sitzungseinstellungen</translation>
    </message>
    <message>
        <source>%1 = %2</source>
        <translation>%1 = %2</translation>
    </message>
    <message>
        <source>Session running</source>
        <translation>Sitzung läuft</translation>
    </message>
    <message>
        <source>A session is running. Quitting stops it at once and holds the joint where it is. Quit anyway?</source>
        <translation>Eine Sitzung läuft. Beenden stoppt sie sofort und hält das Gelenk in seiner Position. Trotzdem beenden?</translation>
    </message>
    <message>
        <source>&amp;Training</source>
        <translation>&amp;Training</translation>
    </message>
    <message>
        <source>&amp;History</source>
        <translation>&amp;Verlauf</translation>
    </message>
    <message>
        <source>&amp;Users</source>
        <translation>&amp;Benutzer</translation>
    </message>
    <message>
        <source>Au&amp;dit</source>
        <translation>Au&amp;dit</translation>
    </message>
    <message>
        <source>Setti&amp;ngs…</source>
        <translation>Ei&amp;nstellungen…</translation>
    </message>
    <message>
        <source>Safety e&amp;vents of this session</source>
        <translation>Sicherheits&amp;ereignisse dieser Sitzung</translation>
    </message>
    <message>
        <source>Resume (F6)</source>
        <translation>Fortsetzen (F6)</translation>
    </message>
    <message>
        <source>Pause (F6)</source>
        <translation>Pause (F6)</translation>
    </message>
    <message>
        <source>SAFE STOP: %1. The joint is held where it is; find the cause, then acknowledge.</source>
        <translation>SICHERHEITSSTOPP: %1. Das Gelenk wird in seiner Position gehalten; Ursache klären, dann quittieren.</translation>
    </message>
    <message>
        <source>Latency p99: — (virtual time)</source>
        <translation>Latenz p99: — (virtuelle Zeit)</translation>
    </message>
    <message>
        <source>Loop: virtual time</source>
        <translation>Regelkreis: virtuelle Zeit</translation>
    </message>
    <message>
        <source>Paused: patient resisting</source>
        <translation>Pausiert: Patient widersetzt sich</translation>
    </message>
    <message>
        <source>reversal %1 of at most %2 in a short time</source>
        <translation>Umkehr %1 von höchstens %2 in kurzer Zeit</translation>
    </message>
    <message>
        <source>PAUSED: the patient keeps resisting the motion (reverse-on-load %1 times in a short time). Check on the patient, then resume, change the range, or stop.</source>
        <translation>PAUSIERT: Der Patient widersetzt sich weiter der Bewegung (%1 Umkehrungen bei Last in kurzer Zeit). Nach dem Patienten sehen, dann fortsetzen, den Bereich ändern oder beenden.</translation>
    </message>
    <message>
        <source>Time limit</source>
        <translation>Zeitgrenze</translation>
    </message>
    <message>
        <source>the session ran out of its time limit</source>
        <translation>die Sitzung hat ihre Zeitgrenze überschritten</translation>
    </message>
    <message>
        <source>STOPPED: the session did not end within its time limit.</source>
        <translation>BEENDET: Die Sitzung endete nicht innerhalb ihrer Zeitgrenze.</translation>
    </message>
    <message>
        <source>&amp;Commissioning</source>
        <translation>&amp;Inbetriebnahme</translation>
    </message>
</context>
<context>
    <name>softcpm::MarginWarning</name>
    <message>
        <source>No identified model: the margins of these gains are not known.</source>
        <translation>Kein identifiziertes Modell: Die Reserven dieser Verstärkungen sind nicht bekannt.</translation>
    </message>
    <message>
        <source>The margins of this controller cannot be predicted.</source>
        <translation>Die Reserven dieses Reglers lassen sich nicht vorhersagen.</translation>
    </message>
    <message>
        <source>Predicted phase margin %1 deg, gain margin %2 dB at %3 Hz.</source>
        <translation>Vorhergesagte Phasenreserve %1°, Amplitudenreserve %2 dB bei %3 Hz.</translation>
    </message>
    <message>
        <source>Low phase margin</source>
        <translation>Geringe Phasenreserve</translation>
    </message>
    <message>
        <source>With these %1 gains the identified machine&apos;s loop model predicts a phase margin of %2 deg, below %3 deg: the joint may ring or oscillate.

%4

Apply them anyway? Your confirmation is recorded in the audit log.</source>
        <translation>Mit diesen %1-Verstärkungen sagt das Regelkreismodell der identifizierten Maschine eine Phasenreserve von %2° voraus, unter %3°: Das Gelenk kann nachschwingen oder schwingen.

%4

Trotzdem anwenden? Ihre Bestätigung wird im Audit-Protokoll festgehalten.</translation>
    </message>
    <message>
        <source>Apply anyway</source>
        <translation>Trotzdem anwenden</translation>
    </message>
    <message>
        <source>Not applied: the predicted phase margin is %1 deg, below %2 deg.</source>
        <translation>Nicht angewendet: Die vorhergesagte Phasenreserve beträgt %1°, unter %2°.</translation>
    </message>
    <message>
        <source>Not applied: the confirmation could not be written to the audit log: %1</source>
        <translation>Nicht angewendet: Die Bestätigung konnte nicht ins Audit-Protokoll geschrieben werden: %1</translation>
    </message>
    <message>
        <source>Applied against the warning (recorded): %1</source>
        <translation>Trotz Warnung angewendet (protokolliert): %1</translation>
    </message>
</context>
<context>
    <name>softcpm::MotionPreview</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>%1 min %2 s</source>
        <translation>%1 min %2 s</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Planned motion</source>
        <translation>Geplante Bewegung</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>Winkel (deg)</translation>
    </message>
    <message>
        <source>Planned angle</source>
        <translation>Geplanter Winkel</translation>
    </message>
    <message>
        <source>Preview of the planned motion</source>
        <translation>Vorschau der geplanten Bewegung</translation>
    </message>
    <message>
        <source>Planned session time</source>
        <translation>Geplante Sitzungsdauer</translation>
    </message>
    <message>
        <source>prescribed lower %1</source>
        <translation>verordnet unten %1</translation>
    </message>
    <message>
        <source>prescribed upper %1</source>
        <translation>verordnet oben %1</translation>
    </message>
    <message>
        <source>No preview: the settings are not complete.</source>
        <translation>Keine Vorschau: Die Einstellungen sind unvollständig.</translation>
    </message>
    <message>
        <source>No preview: %1</source>
        <translation>Keine Vorschau: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n cycle(s), %1 of motion; about %2 in all with the checks, the approach and the return to rest.</source>
        <translation>
            <numerusform>%n Zyklus, %1 Bewegung; insgesamt etwa %2 mit Prüfungen, Anfahrt und Rückkehr in die Ruhelage.</numerusform>
            <numerusform>%n Zyklen, %1 Bewegung; insgesamt etwa %2 mit Prüfungen, Anfahrt und Rückkehr in die Ruhelage.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The plot shows the first %n cycle(s).</source>
        <translation>
            <numerusform>Das Diagramm zeigt %n Zyklus (den ersten).</numerusform>
            <numerusform>Das Diagramm zeigt die ersten %n Zyklen.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>softcpm::PatientsPage</name>
    <message>
        <source>&amp;Search:</source>
        <translation>&amp;Suche:</translation>
    </message>
    <message>
        <source>Record number or name</source>
        <translation>Aktennummer oder Name</translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation>Patienten suchen</translation>
    </message>
    <message>
        <source>Record no.</source>
        <translation>Aktennr.</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Born</source>
        <translation>Geboren</translation>
    </message>
    <message>
        <source>Joint / side</source>
        <translation>Gelenk / Seite</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patienten</translation>
    </message>
    <message>
        <source>&amp;New patient</source>
        <translation>&amp;Neuer Patient</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>Neuer Patient</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>&amp;Record number:</source>
        <translation>&amp;Aktennummer:</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>Aktennummer</translation>
    </message>
    <message>
        <source>Unique, 1 to 64 characters</source>
        <translation>Eindeutig, 1 bis 64 Zeichen</translation>
    </message>
    <message>
        <source>Na&amp;me:</source>
        <translation>Na&amp;me:</translation>
    </message>
    <message>
        <source>&amp;Date of birth:</source>
        <translation>&amp;Geburtsdatum:</translation>
    </message>
    <message>
        <source>Date of birth</source>
        <translation>Geburtsdatum</translation>
    </message>
    <message>
        <source>&amp;Joint:</source>
        <translation>Ge&amp;lenk:</translation>
    </message>
    <message>
        <source>Treated joint</source>
        <translation>Behandeltes Gelenk</translation>
    </message>
    <message>
        <source>S&amp;ide:</source>
        <translation>S&amp;eite:</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>N&amp;otizen:</translation>
    </message>
    <message>
        <source>Patient notes</source>
        <translation>Notizen zum Patienten</translation>
    </message>
    <message>
        <source>Patient form problem</source>
        <translation>Problem im Patientenformular</translation>
    </message>
    <message>
        <source>&amp;Add patient</source>
        <translation>Patient &amp;hinzufügen</translation>
    </message>
    <message>
        <source>S&amp;ave changes</source>
        <translation>Änderungen spei&amp;chern</translation>
    </message>
    <message>
        <source>Prescriptions (newest first)</source>
        <translation>Verordnungen (neueste zuerst)</translation>
    </message>
    <message>
        <source>Valid from</source>
        <translation>Gültig ab</translation>
    </message>
    <message>
        <source>Lower (°)</source>
        <translation>Unten (°)</translation>
    </message>
    <message>
        <source>Upper (°)</source>
        <translation>Oben (°)</translation>
    </message>
    <message>
        <source>Max speed (°/s)</source>
        <translation>Max. Geschw. (°/s)</translation>
    </message>
    <message>
        <source>Minutes</source>
        <translation>Minuten</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Prescriptions</source>
        <translation>Verordnungen</translation>
    </message>
    <message>
        <source>&amp;Lower angle:</source>
        <translation>&amp;Unterer Winkel:</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Prescribed lower angle</source>
        <translation>Verordneter unterer Winkel</translation>
    </message>
    <message>
        <source>-40 to 40 °</source>
        <translation>-40 bis 40 °</translation>
    </message>
    <message>
        <source>&amp;Upper angle:</source>
        <translation>O&amp;berer Winkel:</translation>
    </message>
    <message>
        <source>Prescribed upper angle</source>
        <translation>Verordneter oberer Winkel</translation>
    </message>
    <message>
        <source>-40 to 40 °, at least 5 ° above the lower angle</source>
        <translation>-40 bis 40 °, mindestens 5 ° über dem unteren Winkel</translation>
    </message>
    <message>
        <source>Max s&amp;peed:</source>
        <translation>Max. Geschwindig&amp;keit:</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Prescribed maximum speed</source>
        <translation>Verordnete Höchstgeschwindigkeit</translation>
    </message>
    <message>
        <source>0.5 to 60 °/s</source>
        <translation>0,5 bis 60 °/s</translation>
    </message>
    <message>
        <source>Session &amp;time:</source>
        <translation>Sitzungs&amp;dauer:</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Prescribed session time</source>
        <translation>Verordnete Sitzungsdauer</translation>
    </message>
    <message>
        <source>1 to 600 minutes per session</source>
        <translation>1 bis 600 Minuten pro Sitzung</translation>
    </message>
    <message>
        <source>&amp;Valid from:</source>
        <translation>G&amp;ültig ab:</translation>
    </message>
    <message>
        <source>Prescription valid from</source>
        <translation>Verordnung gültig ab</translation>
    </message>
    <message>
        <source>Prescription notes</source>
        <translation>Notizen zur Verordnung</translation>
    </message>
    <message>
        <source>Prescription form problem</source>
        <translation>Problem im Verordnungsformular</translation>
    </message>
    <message>
        <source>New &amp;prescription</source>
        <translation>Neue &amp;Verordnung</translation>
    </message>
    <message>
        <source>New prescription</source>
        <translation>Neue Verordnung</translation>
    </message>
    <message>
        <source>Knee</source>
        <translation>Knie</translation>
    </message>
    <message>
        <source>Elbow</source>
        <translation>Ellenbogen</translation>
    </message>
    <message>
        <source>Ankle</source>
        <translation>Sprunggelenk</translation>
    </message>
    <message>
        <source>Wrist</source>
        <translation>Handgelenk</translation>
    </message>
    <message>
        <source>Shoulder</source>
        <translation>Schulter</translation>
    </message>
    <message>
        <source>Hip</source>
        <translation>Hüfte</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>Es ist keine Aktendatenbank geöffnet.</translation>
    </message>
    <message>
        <source>Log in to change patient records.</source>
        <translation>Bitte anmelden, um Patientenakten zu ändern.</translation>
    </message>
    <message>
        <source>Choose or save a patient first.</source>
        <translation>Bitte zuerst einen Patienten wählen oder speichern.</translation>
    </message>
    <message>
        <source>Not&amp;es:</source>
        <translation>No&amp;tizen:</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>Therapieplan</translation>
    </message>
    <message>
        <source>T&amp;herapy plan…</source>
        <translation>T&amp;herapieplan…</translation>
    </message>
    <message>
        <source>Therapy plan of the chosen prescription</source>
        <translation>Therapieplan der gewählten Verordnung</translation>
    </message>
    <message>
        <source>How range and speed progress from session to session towards a goal, inside the chosen prescription (the newest when none is chosen).</source>
        <translation>Wie Bereich und Geschwindigkeit von Sitzung zu Sitzung zu einem Ziel fortschreiten, innerhalb der gewählten Verordnung (der neuesten, wenn keine gewählt ist).</translation>
    </message>
    <message>
        <source>%1 to %2 ° → %3 to %4 °, %5 → %6 °/s</source>
        <translation>%1 bis %2 ° → %3 bis %4 °, %5 → %6 °/s</translation>
    </message>
</context>
<context>
    <name>softcpm::PlotPanel</name>
    <message>
        <source>&amp;Window:</source>
        <translation>Zeit&amp;fenster:</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Plot time window</source>
        <translation>Zeitfenster der Diagramme</translation>
    </message>
    <message>
        <source>How many seconds the plots show</source>
        <translation>Wie viele Sekunden die Diagramme zeigen</translation>
    </message>
    <message>
        <source>Freeze (F9)</source>
        <translation>Einfrieren (F9)</translation>
    </message>
    <message>
        <source>Freeze plots</source>
        <translation>Diagramme einfrieren</translation>
    </message>
    <message>
        <source>Stop scrolling to inspect the plots while the session goes on (F9). Frozen: drag to zoom, Shift+drag to pan, right click to return.</source>
        <translation>Scrollen anhalten, um die Diagramme bei laufender Sitzung zu prüfen (F9). Eingefroren: Ziehen zum Zoomen, Shift+Ziehen zum Verschieben, Rechtsklick zum Zurückkehren.</translation>
    </message>
    <message>
        <source>&amp;Autoscale</source>
        <translation>&amp;Autoskalierung</translation>
    </message>
    <message>
        <source>Autoscale the value axes</source>
        <translation>Wertachsen automatisch skalieren</translation>
    </message>
    <message>
        <source>Fit each value axis to the data shown</source>
        <translation>Jede Wertachse an die angezeigten Daten anpassen</translation>
    </message>
    <message>
        <source>&amp;Engineer curves</source>
        <translation>&amp;Ingenieurskurven</translation>
    </message>
    <message>
        <source>Show engineer curves</source>
        <translation>Ingenieurskurven anzeigen</translation>
    </message>
    <message>
        <source>Show the sliding variable with its boundary layer, f̂ and the fuzzy activations</source>
        <translation>Gleitvariable mit Grenzschicht, f̂ und Fuzzy-Aktivierungen anzeigen</translation>
    </message>
    <message>
        <source>Frozen: drag to zoom, Shift+drag to pan, right click to return</source>
        <translation>Eingefroren: Ziehen zum Zoomen, Shift+Ziehen zum Verschieben, Rechtsklick zum Zurückkehren</translation>
    </message>
    <message>
        <source>Joint angle</source>
        <translation>Gelenkwinkel</translation>
    </message>
    <message>
        <source>Angle (°)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>Joint angle plot</source>
        <translation>Diagramm Gelenkwinkel</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>Measured</source>
        <translation>Gemessen</translation>
    </message>
    <message>
        <source>Tracking error (measured − reference)</source>
        <translation>Folgefehler (gemessen − Sollwert)</translation>
    </message>
    <message>
        <source>Error (°)</source>
        <translation>Fehler (°)</translation>
    </message>
    <message>
        <source>Tracking error plot</source>
        <translation>Diagramm Folgefehler</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Muscle pressures</source>
        <translation>Muskeldrücke</translation>
    </message>
    <message>
        <source>Pressure (bar)</source>
        <translation>Druck (bar)</translation>
    </message>
    <message>
        <source>Muscle pressure plot</source>
        <translation>Diagramm Muskeldrücke</translation>
    </message>
    <message>
        <source>A commanded</source>
        <translation>A vorgegeben</translation>
    </message>
    <message>
        <source>A measured</source>
        <translation>A gemessen</translation>
    </message>
    <message>
        <source>B commanded</source>
        <translation>B vorgegeben</translation>
    </message>
    <message>
        <source>B measured</source>
        <translation>B gemessen</translation>
    </message>
    <message>
        <source>Control signal Δp</source>
        <translation>Stellgröße Δp</translation>
    </message>
    <message>
        <source>Δp (bar)</source>
        <translation>Δp (bar)</translation>
    </message>
    <message>
        <source>Control signal plot</source>
        <translation>Diagramm Stellgröße</translation>
    </message>
    <message>
        <source>Δp</source>
        <translation>Δp</translation>
    </message>
    <message>
        <source>Sliding variable s and boundary layer ±φ</source>
        <translation>Gleitvariable s und Grenzschicht ±φ</translation>
    </message>
    <message>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <source>Sliding variable plot</source>
        <translation>Diagramm Gleitvariable</translation>
    </message>
    <message>
        <source>+φ</source>
        <translation>+φ</translation>
    </message>
    <message>
        <source>−φ</source>
        <translation>−φ</translation>
    </message>
    <message>
        <source>Estimated dynamics f̂</source>
        <translation>Geschätzte Dynamik f̂</translation>
    </message>
    <message>
        <source>f̂ (°/s²)</source>
        <translation>f̂ (°/s²)</translation>
    </message>
    <message>
        <source>Estimated dynamics plot</source>
        <translation>Diagramm geschätzte Dynamik</translation>
    </message>
    <message>
        <source>f̂</source>
        <translation>f̂</translation>
    </message>
    <message>
        <source>Fuzzy activations ξ (white 0, dark blue 1)</source>
        <translation>Fuzzy-Aktivierungen ξ (weiß 0, dunkelblau 1)</translation>
    </message>
    <message>
        <source>Set</source>
        <translation>Menge</translation>
    </message>
    <message>
        <source>Fuzzy activation strip</source>
        <translation>Fuzzy-Aktivierungsstreifen</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>Patient stop</source>
        <translation>Patientenstopp</translation>
    </message>
    <message>
        <source>Reverse</source>
        <translation>Umkehr</translation>
    </message>
    <message>
        <source>Fault</source>
        <translation>Störung</translation>
    </message>
    <message>
        <source>E-stop</source>
        <translation>NOT-AUS</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Verstärkung</translation>
    </message>
    <message>
        <source>Lower %1°</source>
        <translation>Unten %1°</translation>
    </message>
    <message>
        <source>Upper %1°</source>
        <translation>Oben %1°</translation>
    </message>
    <message>
        <source>Prescribed min %1°</source>
        <translation>Verordnet min. %1°</translation>
    </message>
    <message>
        <source>Prescribed max %1°</source>
        <translation>Verordnet max. %1°</translation>
    </message>
</context>
<context>
    <name>softcpm::ProgressView</name>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>Erreichter Bereich</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>Folgefehler</translation>
    </message>
    <message>
        <source>RMS error (deg)</source>
        <translation>RMS-Fehler (°)</translation>
    </message>
    <message>
        <source>Resistance</source>
        <translation>Widerstand</translation>
    </message>
    <message>
        <source>Load (Nm)</source>
        <translation>Last (Nm)</translation>
    </message>
    <message>
        <source>Reverse on load (count)</source>
        <translation>Umkehr bei Last (Anzahl)</translation>
    </message>
    <message>
        <source>Completed vs prescribed time</source>
        <translation>Absolvierte und verordnete Zeit</translation>
    </message>
    <message>
        <source>Time (min)</source>
        <translation>Zeit (min)</translation>
    </message>
    <message>
        <source>Range reached (min to max)</source>
        <translation>Erreichter Bereich (Min. bis Max.)</translation>
    </message>
    <message>
        <source>Prescribed limits</source>
        <translation>Verordnete Grenzen</translation>
    </message>
    <message>
        <source>RMS tracking error</source>
        <translation>RMS-Folgefehler</translation>
    </message>
    <message>
        <source>Peak load</source>
        <translation>Spitzenlast</translation>
    </message>
    <message>
        <source>Mean load</source>
        <translation>Mittlere Last</translation>
    </message>
    <message>
        <source>Reverse on load</source>
        <translation>Umkehr bei Last</translation>
    </message>
    <message>
        <source>Completed</source>
        <translation>Absolviert</translation>
    </message>
    <message>
        <source>Prescribed</source>
        <translation>Verordnet</translation>
    </message>
    <message>
        <source>Range reached per session</source>
        <translation>Erreichter Bereich je Sitzung</translation>
    </message>
    <message>
        <source>Tracking error per session</source>
        <translation>Folgefehler je Sitzung</translation>
    </message>
    <message>
        <source>Resistance per session</source>
        <translation>Widerstand je Sitzung</translation>
    </message>
    <message>
        <source>Completed versus prescribed time per session</source>
        <translation>Absolvierte gegenüber verordneter Zeit je Sitzung</translation>
    </message>
    <message>
        <source>No.</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Range (deg)</source>
        <translation>Bereich (°)</translation>
    </message>
    <message>
        <source>Peak load (Nm)</source>
        <translation>Spitzenlast (Nm)</translation>
    </message>
    <message>
        <source>Mean load (Nm)</source>
        <translation>Mittlere Last (Nm)</translation>
    </message>
    <message>
        <source>Completed / prescribed (min)</source>
        <translation>Absolviert / verordnet (min)</translation>
    </message>
    <message>
        <source>Sessions of the patient</source>
        <translation>Sitzungen des Patienten</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>Progress: choose a patient on the Patients page</source>
        <translation>Verlauf: Bitte auf der Seite Patienten einen Patienten wählen</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>Verlauf von %1</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 bis %2</translation>
    </message>
    <message>
        <source>%1 / %2</source>
        <translation>%1 / %2</translation>
    </message>
    <message>
        <source>Planned range (therapy plan)</source>
        <translation>Geplanter Bereich (Therapieplan)</translation>
    </message>
    <message>
        <source>Plan step</source>
        <translation>Planschritt</translation>
    </message>
    <message>
        <source>Planned</source>
        <translation>Geplant</translation>
    </message>
    <message>
        <source>Accepted</source>
        <translation>Übernommen</translation>
    </message>
    <message>
        <source>%1 to %2, %3 deg/s</source>
        <translation>%1 bis %2, %3 °/s</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>as planned</source>
        <translation>wie geplant</translation>
    </message>
    <message>
        <source>Planned speed</source>
        <translation>Geplante Geschwindigkeit</translation>
    </message>
    <message>
        <source>Speed run</source>
        <translation>Gefahrene Geschwindigkeit</translation>
    </message>
    <message>
        <source>Speed (deg/s)</source>
        <translation>Geschwindigkeit (°/s)</translation>
    </message>
</context>
<context>
    <name>softcpm::Records</name>
    <message>
        <source>The Qt SQL driver %1 is not installed (Debian: libqt6sql6-sqlite for SQLite, libqt6sql6-psql for PostgreSQL).</source>
        <translation>Der Qt-SQL-Treiber %1 ist nicht installiert (Debian: libqt6sql6-sqlite für SQLite, libqt6sql6-psql für PostgreSQL).</translation>
    </message>
    <message>
        <source>%1 was written by a newer SoftCPM (schema %2); this program knows schema %3. It was not changed.</source>
        <translation>%1 wurde von einer neueren SoftCPM-Version geschrieben (Schema %2); dieses Programm kennt Schema %3. Nichts wurde geändert.</translation>
    </message>
    <message>
        <source>%1 is not a SoftCPM records database (it holds other data and no SoftCPM schema_info). It was not changed.</source>
        <translation>%1 ist keine SoftCPM-Aufzeichnungsdatenbank (sie enthält andere Daten und keine SoftCPM-schema_info). Nichts wurde geändert.</translation>
    </message>
    <message>
        <source>reading the database&apos;s tables</source>
        <translation>Lesen der Datenbanktabellen</translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>%1 is not a SoftCPM records database (it is not an SQLite file). It was not changed.</source>
        <translation>%1 ist keine SoftCPM-Aufzeichnungsdatenbank (keine SQLite-Datei). Nichts wurde geändert.</translation>
    </message>
    <message>
        <source>%1 is damaged (integrity check: %2). It was not changed.</source>
        <translation>%1 ist beschädigt (Integritätsprüfung: %2). Nichts wurde geändert.</translation>
    </message>
    <message>
        <source>%1 is damaged (%2). It was not changed.</source>
        <translation>%1 ist beschädigt (%2). Nichts wurde geändert.</translation>
    </message>
    <message>
        <source>The database location is empty; give %1.</source>
        <translation>Der Datenbank-Speicherort ist leer; geben Sie %1 an.</translation>
    </message>
    <message>
        <source>The database location &quot;sqlite:&quot; has no file path.</source>
        <translation>Der Datenbank-Speicherort &quot;sqlite:&quot; hat keinen Dateipfad.</translation>
    </message>
    <message>
        <source>The database kind &quot;%1&quot; is not supported; give %2.</source>
        <translation>Die Datenbankart &quot;%1&quot; wird nicht unterstützt; geben Sie %2 an.</translation>
    </message>
    <message>
        <source>The PostgreSQL port must be between 1 and 65535 (got %1).</source>
        <translation>Der PostgreSQL-Port muss zwischen 1 und 65535 liegen (erhalten: %1).</translation>
    </message>
    <message>
        <source>This system has no folder for application data.</source>
        <translation>Dieses System hat keinen Ordner für Anwendungsdaten.</translation>
    </message>
    <message>
        <source>The database location has no file path.</source>
        <translation>Beim Datenbank-Speicherort fehlt der Dateipfad.</translation>
    </message>
    <message>
        <source>%1 is not a file. It was not changed.</source>
        <translation>%1 ist keine Datei und wurde nicht geändert.</translation>
    </message>
    <message>
        <source>setting up the connection</source>
        <translation>Einrichten der Verbindung</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>setting up %1</source>
        <translation>Einrichten von %1</translation>
    </message>
    <message>
        <source>Cannot switch %1 to write-ahead logging (journal mode is &quot;%2&quot;).</source>
        <translation>%1 kann nicht auf Write-Ahead-Logging umgestellt werden (Journalmodus ist „%2“).</translation>
    </message>
    <message>
        <source>closing interrupted sessions</source>
        <translation>Schließen unterbrochener Sitzungen</translation>
    </message>
    <message>
        <source>checking running sessions</source>
        <translation>Prüfen laufender Sitzungen</translation>
    </message>
    <message>
        <source>marking session %1 as being recorded</source>
        <translation>Markieren der Sitzung %1 als in Aufzeichnung</translation>
    </message>
    <message>
        <source>Session %1 is being recorded elsewhere.</source>
        <translation>Sitzung %1 wird bereits anderswo aufgezeichnet.</translation>
    </message>
    <message>
        <source>Cannot create the lock file %1 of session %2.</source>
        <translation>Die Sperrdatei %1 der Sitzung %2 kann nicht erstellt werden.</translation>
    </message>
    <message>
        <source>%1 must be %2 to %3 characters long (it has %4).</source>
        <translation>%1 muss %2 bis %3 Zeichen lang sein (hat %4).</translation>
    </message>
    <message>
        <source>%1 may have at most %2 characters (it has %3).</source>
        <translation>%1 darf höchstens %2 Zeichen haben (hat %3).</translation>
    </message>
    <message>
        <source>%1 must be between %2 and %3 %4 (got %5).</source>
        <translation>%1 muss zwischen %2 und %3 %4 liegen (erhalten: %5).</translation>
    </message>
    <message>
        <source>Login must be 1 to 64 characters of A-Z, a-z, 0-9, &apos;.&apos;, &apos;_&apos; or &apos;-&apos; (got &quot;%1&quot;).</source>
        <translation>Der Login muss aus 1 bis 64 Zeichen aus A-Z, a-z, 0-9, &apos;.&apos;, &apos;_&apos; oder &apos;-&apos; bestehen (erhalten: „%1“).</translation>
    </message>
    <message>
        <source>Password must be 8 to 1024 characters long (it has %1).</source>
        <translation>Das Passwort muss 8 bis 1024 Zeichen lang sein (hat %1).</translation>
    </message>
    <message>
        <source>Record number</source>
        <translation>Aktennummer</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Date of birth must be a valid date between 1900-01-01 and today (got &quot;%1&quot;).</source>
        <translation>Das Geburtsdatum muss ein gültiges Datum zwischen 1900-01-01 und heute sein (erhalten: „%1“).</translation>
    </message>
    <message>
        <source>invalid</source>
        <translation>ungültig</translation>
    </message>
    <message>
        <source>Joint must be one of %1 (got &quot;%2&quot;).</source>
        <translation>Das Gelenk muss eines von %1 sein (erhalten: „%2“).</translation>
    </message>
    <message>
        <source>Side must be left or right (got &quot;%1&quot;).</source>
        <translation>Die Seite muss links oder rechts sein (erhalten: „%1“).</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <source>Lower limit</source>
        <translation>Untergrenze</translation>
    </message>
    <message>
        <source>Upper limit</source>
        <translation>Obergrenze</translation>
    </message>
    <message>
        <source>Upper limit must be at least 5 ° above the lower limit (lower %1 °, upper %2 °).</source>
        <translation>Die Obergrenze muss mindestens 5 ° über der Untergrenze liegen (unten %1 °, oben %2 °).</translation>
    </message>
    <message>
        <source>Maximum speed</source>
        <translation>Höchstgeschwindigkeit</translation>
    </message>
    <message>
        <source>Session time</source>
        <translation>Sitzungsdauer</translation>
    </message>
    <message>
        <source>minutes</source>
        <translation>Minuten</translation>
    </message>
    <message>
        <source>Valid from must be a valid date.</source>
        <translation>„Gültig ab“ muss ein gültiges Datum sein.</translation>
    </message>
    <message>
        <source>writing the audit log</source>
        <translation>Schreiben des Audit-Protokolls</translation>
    </message>
    <message>
        <source>reading users</source>
        <translation>Lesen der Benutzer</translation>
    </message>
    <message>
        <source>%1 needs a signed-in user (&quot;%2&quot; is not a known user).</source>
        <translation>%1 erfordert einen angemeldeten Benutzer („%2“ ist kein bekannter Benutzer).</translation>
    </message>
    <message>
        <source>reading the records</source>
        <translation>Lesen der Akten</translation>
    </message>
    <message>
        <source>There is no patient with id %1.</source>
        <translation>Es gibt keinen Patienten mit der ID %1.</translation>
    </message>
    <message>
        <source>saving the user</source>
        <translation>Speichern des Benutzers</translation>
    </message>
    <message>
        <source>%1 needs an active user; %2 is deactivated.</source>
        <translation>%1 erfordert einen aktiven Benutzer; %2 ist deaktiviert.</translation>
    </message>
    <message>
        <source>%1 needs the %2 role (%3 is %4).</source>
        <translation>%1 erfordert die Rolle %2 (%3 ist %4).</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>Vollständiger Name</translation>
    </message>
    <message>
        <source>creating the administrator</source>
        <translation>Anlegen des Administrators</translation>
    </message>
    <message>
        <source>The first administrator exists already; further users are created by an administrator.</source>
        <translation>Der erste Administrator existiert bereits; weitere Benutzer legt ein Administrator an.</translation>
    </message>
    <message>
        <source>signing in</source>
        <translation>Anmelden</translation>
    </message>
    <message>
        <source>Creating users</source>
        <translation>Anlegen von Benutzern</translation>
    </message>
    <message>
        <source>creating the user</source>
        <translation>Anlegen des Benutzers</translation>
    </message>
    <message>
        <source>Login &quot;%1&quot; is taken already; choose another.</source>
        <translation>Der Login „%1“ ist bereits vergeben; wählen Sie einen anderen.</translation>
    </message>
    <message>
        <source>Changing user roles</source>
        <translation>Ändern von Benutzerrollen</translation>
    </message>
    <message>
        <source>changing the user&apos;s role</source>
        <translation>Ändern der Benutzerrolle</translation>
    </message>
    <message>
        <source>There is no user with id %1.</source>
        <translation>Es gibt keinen Benutzer mit der ID %1.</translation>
    </message>
    <message>
        <source>%1 is the last active administrator; make another user administrator first.</source>
        <translation>%1 ist der letzte aktive Administrator; machen Sie zuerst einen anderen Benutzer zum Administrator.</translation>
    </message>
    <message>
        <source>Activating or deactivating users</source>
        <translation>Aktivieren oder Deaktivieren von Benutzern</translation>
    </message>
    <message>
        <source>changing the user&apos;s state</source>
        <translation>Ändern des Benutzerstatus</translation>
    </message>
    <message>
        <source>%1 is the last active administrator and cannot be deactivated; make another user administrator first.</source>
        <translation>%1 ist der letzte aktive Administrator und kann nicht deaktiviert werden; machen Sie zuerst einen anderen Benutzer zum Administrator.</translation>
    </message>
    <message>
        <source>Changing your password</source>
        <translation>Ändern Ihres Passworts</translation>
    </message>
    <message>
        <source>Changing another user&apos;s password</source>
        <translation>Ändern des Passworts eines anderen Benutzers</translation>
    </message>
    <message>
        <source>changing the password</source>
        <translation>Ändern des Passworts</translation>
    </message>
    <message>
        <source>Adding patients</source>
        <translation>Hinzufügen von Patienten</translation>
    </message>
    <message>
        <source>adding the patient</source>
        <translation>Hinzufügen des Patienten</translation>
    </message>
    <message>
        <source>Record number &quot;%1&quot; belongs to another patient already.</source>
        <translation>Die Aktennummer „%1“ gehört bereits zu einem anderen Patienten.</translation>
    </message>
    <message>
        <source>Changing patients</source>
        <translation>Ändern von Patienten</translation>
    </message>
    <message>
        <source>changing the patient</source>
        <translation>Ändern des Patienten</translation>
    </message>
    <message>
        <source>reading patients</source>
        <translation>Lesen der Patienten</translation>
    </message>
    <message>
        <source>Adding prescriptions</source>
        <translation>Hinzufügen von Verordnungen</translation>
    </message>
    <message>
        <source>adding the prescription</source>
        <translation>Hinzufügen der Verordnung</translation>
    </message>
    <message>
        <source>reading prescriptions</source>
        <translation>Lesen der Verordnungen</translation>
    </message>
    <message>
        <source>Saving CPM presets</source>
        <translation>Speichern von CPM-Vorlagen</translation>
    </message>
    <message>
        <source>Preset name</source>
        <translation>Vorlagenname</translation>
    </message>
    <message>
        <source>Preset settings are empty.</source>
        <translation>Die Vorlageneinstellungen sind leer.</translation>
    </message>
    <message>
        <source>saving the preset</source>
        <translation>Speichern der Vorlage</translation>
    </message>
    <message>
        <source>Deleting CPM presets</source>
        <translation>Löschen von CPM-Vorlagen</translation>
    </message>
    <message>
        <source>deleting the preset</source>
        <translation>Löschen der Vorlage</translation>
    </message>
    <message>
        <source>There is no preset with id %1.</source>
        <translation>Es gibt keine Vorlage mit der ID %1.</translation>
    </message>
    <message>
        <source>reading presets</source>
        <translation>Lesen der Vorlagen</translation>
    </message>
    <message>
        <source>Saving gain sets</source>
        <translation>Speichern von Verstärkungssätzen</translation>
    </message>
    <message>
        <source>Gain set name</source>
        <translation>Name des Verstärkungssatzes</translation>
    </message>
    <message>
        <source>Controller must be one of %1 (got &quot;%2&quot;).</source>
        <translation>Der Regler muss einer von %1 sein (erhalten: „%2“).</translation>
    </message>
    <message>
        <source>The gain set has no parameters.</source>
        <translation>Der Verstärkungssatz hat keine Parameter.</translation>
    </message>
    <message>
        <source>saving the gain set</source>
        <translation>Speichern des Verstärkungssatzes</translation>
    </message>
    <message>
        <source>reading gain sets</source>
        <translation>Lesen der Verstärkungssätze</translation>
    </message>
    <message>
        <source>Changing gains</source>
        <translation>Ändern von Verstärkungen</translation>
    </message>
    <message>
        <source>Parameter name</source>
        <translation>Parametername</translation>
    </message>
    <message>
        <source>%1 must be a finite number.</source>
        <translation>%1 muss eine endliche Zahl sein.</translation>
    </message>
    <message>
        <source>recording the gain change</source>
        <translation>Aufzeichnen der Verstärkungsänderung</translation>
    </message>
    <message>
        <source>Changing the calibration</source>
        <translation>Ändern der Kalibrierung</translation>
    </message>
    <message>
        <source>Calibration channel</source>
        <translation>Kalibrierkanal</translation>
    </message>
    <message>
        <source>recording the calibration</source>
        <translation>Aufzeichnen der Kalibrierung</translation>
    </message>
    <message>
        <source>Starting sessions</source>
        <translation>Starten von Sitzungen</translation>
    </message>
    <message>
        <source>A session on a real device needs a patient; choose one first.</source>
        <translation>Eine Sitzung an einem echten Gerät braucht einen Patienten; wählen Sie zuerst einen aus.</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>starting the session</source>
        <translation>Starten der Sitzung</translation>
    </message>
    <message>
        <source>A finished session needs a final status (not running).</source>
        <translation>Eine beendete Sitzung braucht einen Endstatus (nicht „läuft“).</translation>
    </message>
    <message>
        <source>finishing the session</source>
        <translation>Beenden der Sitzung</translation>
    </message>
    <message>
        <source>There is no session with id %1.</source>
        <translation>Es gibt keine Sitzung mit der ID %1.</translation>
    </message>
    <message>
        <source>Note kind</source>
        <translation>Notizart</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Notiz</translation>
    </message>
    <message>
        <source>Note time must be a finite number of seconds &gt;= 0 (got %1).</source>
        <translation>Die Notizzeit muss eine endliche Zahl von Sekunden &gt;= 0 sein (erhalten: %1).</translation>
    </message>
    <message>
        <source>adding the session note</source>
        <translation>Hinzufügen der Sitzungsnotiz</translation>
    </message>
    <message>
        <source>reading sessions</source>
        <translation>Lesen der Sitzungen</translation>
    </message>
    <message>
        <source>Reading the audit log</source>
        <translation>Lesen des Audit-Protokolls</translation>
    </message>
    <message>
        <source>reading the audit log</source>
        <translation>Lesen des Audit-Protokolls</translation>
    </message>
    <message>
        <source>creating the records schema</source>
        <translation>Anlegen des Aktenschemas</translation>
    </message>
    <message>
        <source>adding CPM presets to the records schema</source>
        <translation>Hinzufügen der CPM-Vorlagen zum Aktenschema</translation>
    </message>
    <message>
        <source>reading schema_info</source>
        <translation>Lesen von schema_info</translation>
    </message>
    <message>
        <source>The records database has no valid schema version (&quot;%1&quot;).</source>
        <translation>Die Aktendatenbank hat keine gültige Schemaversion („%1“).</translation>
    </message>
    <message>
        <source>migrating the records schema</source>
        <translation>Migrieren des Aktenschemas</translation>
    </message>
    <message>
        <source>locking the records schema</source>
        <translation>Sperren des Aktenschemas</translation>
    </message>
    <message>
        <source>The records schema went back from version %1 to %2 while it was being migrated.</source>
        <translation>Das Aktenschema ist während der Migration von Version %1 auf %2 zurückgegangen.</translation>
    </message>
    <message>
        <source>No migration from schema %1.</source>
        <translation>Keine Migration von Schema %1.</translation>
    </message>
    <message>
        <source>recording the schema version</source>
        <translation>Aufzeichnen der Schemaversion</translation>
    </message>
    <message>
        <source>Error while %1: %2</source>
        <translation>Fehler beim %1: %2</translation>
    </message>
    <message>
        <source>Error while %1: no id was returned.</source>
        <translation>Fehler beim %1: Es wurde keine ID zurückgegeben.</translation>
    </message>
    <message>
        <source>The password comes from libpq: the environment variable PGPASSWORD, a password file (~/.pgpass or the file named by PGPASSFILE, mode 0600, lines HOST:PORT:DATABASE:USER:PASSWORD) or a service file (PGSERVICEFILE or ~/.pg_service.conf, chosen with postgresql://?service=NAME).</source>
        <translation>Das Passwort kommt von libpq: aus der Umgebungsvariablen PGPASSWORD, einer Passwortdatei (~/.pgpass oder die in PGPASSFILE genannte Datei, Modus 0600, Zeilen HOST:PORT:DATENBANK:BENUTZER:PASSWORT) oder einer Service-Datei (PGSERVICEFILE oder ~/.pg_service.conf, gewählt mit postgresql://?service=NAME).</translation>
    </message>
    <message>
        <source> The password file %1 has mode %2: libpq ignores it until only its owner may read it (chmod 600 %1).</source>
        <translation> Die Passwortdatei %1 hat den Modus %2: libpq ignoriert sie, bis nur ihr Besitzer sie lesen darf (chmod 600 %1).</translation>
    </message>
    <message>
        <source>The PostgreSQL location contains a password; SoftCPM refuses it there (a command line is readable by every user of this machine, and settings are kept in a file). Give %1 without the password. %2</source>
        <translation>Der PostgreSQL-Ort enthält ein Passwort; SoftCPM lehnt es dort ab (eine Befehlszeile kann jeder Benutzer dieses Rechners lesen, und Einstellungen liegen in einer Datei). Bitte %1 ohne Passwort angeben. %2</translation>
    </message>
    <message>
        <source>%1 is read-only for this user (%2); SoftCPM needs to write to its records database. It was not changed.</source>
        <translation>%1 ist für diesen Benutzer schreibgeschützt (%2); SoftCPM muss in seine Aktendatenbank schreiben. Sie wurde nicht verändert.</translation>
    </message>
    <message>
        <source>The folder %1 is read-only for this user (%2); SoftCPM needs to create the database&apos;s -wal and -shm files there. %3 was not changed.</source>
        <translation>Der Ordner %1 ist für diesen Benutzer schreibgeschützt (%2); SoftCPM muss dort die -wal- und -shm-Dateien der Datenbank anlegen. %3 wurde nicht verändert.</translation>
    </message>
    <message>
        <source>The PostgreSQL location must start with postgresql:// (two slashes); expected %1.</source>
        <translation>Der PostgreSQL-Ort muss mit postgresql:// (zwei Schrägstriche) beginnen; erwartet: %1.</translation>
    </message>
    <message>
        <source>The PostgreSQL location is not a valid URL; expected %1, with special characters in the user name percent-encoded (%40 for @, %3A for :, %2F for /).</source>
        <translation>Der PostgreSQL-Ort ist keine gültige URL; erwartet: %1, Sonderzeichen im Benutzernamen prozentkodiert (%40 für @, %3A für :, %2F für /).</translation>
    </message>
    <message>
        <source>The PostgreSQL location must not end with &quot;#...&quot;.</source>
        <translation>Der PostgreSQL-Ort darf nicht mit „#...“ enden.</translation>
    </message>
    <message>
        <source>The PostgreSQL location takes one option, ?service=NAME (a service of the PostgreSQL service file); nothing else after the database name.</source>
        <translation>Der PostgreSQL-Ort kennt eine Option, ?service=NAME (ein Service der PostgreSQL-Service-Datei); sonst nichts nach dem Datenbanknamen.</translation>
    </message>
    <message>
        <source>The PostgreSQL service name may hold letters, digits, &apos;_&apos;, &apos;.&apos; and &apos;-&apos; (1 to 63 characters).</source>
        <translation>Der PostgreSQL-Servicename darf Buchstaben, Ziffern, „_“, „.“ und „-“ enthalten (1 bis 63 Zeichen).</translation>
    </message>
    <message>
        <source>The PostgreSQL location has no host; expected %1.</source>
        <translation>Der PostgreSQL-Ort hat keinen Host; erwartet: %1.</translation>
    </message>
    <message>
        <source>The PostgreSQL location has no user name; expected %1.</source>
        <translation>Der PostgreSQL-Ort hat keinen Benutzernamen; erwartet: %1.</translation>
    </message>
    <message>
        <source>The PostgreSQL location needs one database name after the host (%1).</source>
        <translation>Der PostgreSQL-Ort braucht nach dem Host einen Datenbanknamen (%1).</translation>
    </message>
    <message>
        <source>Cannot create the folder for the records: %1</source>
        <translation>Der Ordner für die Akten kann nicht angelegt werden: %1</translation>
    </message>
    <message>
        <source>%1 does not exist; nothing was created (a new records database is created by &quot;softcpm-cli user add&quot; or on request).</source>
        <translation>%1 existiert nicht; es wurde nichts angelegt (eine neue Aktendatenbank legt „softcpm-cli user add“ an oder eine ausdrückliche Anforderung).</translation>
    </message>
    <message>
        <source>Cannot connect to %1: %2%3</source>
        <translation>Keine Verbindung zu %1: %2%3</translation>
    </message>
    <message>
        <source>compacting the records file</source>
        <translation>die Datei der Aufzeichnungen wird verdichtet</translation>
    </message>
    <message>
        <source>Error while reading the samples of session %1: %2</source>
        <translation>Fehler beim Lesen der Messwerte von Sitzung %1: %2</translation>
    </message>
    <message>
        <source>session %1, %2-%3 s (samples %4-%5): damaged block: %6</source>
        <translation>Sitzung %1, %2-%3 s (Messwerte %4-%5): beschädigter Block: %6</translation>
    </message>
    <message>
        <source>the block holds %1 samples from %2, its row says %3 from %4</source>
        <translation>der Block enthält %1 Messwerte ab %2, seine Zeile nennt %3 ab %4</translation>
    </message>
    <message>
        <source>converting the samples to blocks</source>
        <translation>die Messwerte werden in Blöcke umgewandelt</translation>
    </message>
    <message>
        <source>Converting the samples to blocks stored %1 of %2 samples; the database was not changed.</source>
        <translation>Beim Umwandeln in Blöcke wurden %1 von %2 Messwerten gespeichert; die Datenbank wurde nicht verändert.</translation>
    </message>
    <message>
        <source>adding the sample blocks table</source>
        <translation>die Tabelle der Messwertblöcke wird angelegt</translation>
    </message>
    <message>
        <source>adding the session archives table</source>
        <translation>Anlegen der Tabelle der Sitzungsarchive</translation>
    </message>
    <message>
        <source>copying %1</source>
        <translation>Kopieren von %1</translation>
    </message>
    <message>
        <source>reading the sample blocks</source>
        <translation>Lesen der Messwertblöcke</translation>
    </message>
    <message>
        <source>%1: there is no such archive file.</source>
        <translation>%1: Diese Archivdatei gibt es nicht.</translation>
    </message>
    <message>
        <source>%1: cannot be opened as an archive: %2</source>
        <translation>%1: kann nicht als Archiv geöffnet werden: %2</translation>
    </message>
    <message>
        <source>writing the archive</source>
        <translation>Schreiben des Archivs</translation>
    </message>
    <message>
        <source>There is no session %1.</source>
        <translation>Es gibt keine Sitzung %1.</translation>
    </message>
    <message>
        <source>closing the archive</source>
        <translation>Schließen des Archivs</translation>
    </message>
    <message>
        <source>reading the session archives</source>
        <translation>Lesen der Sitzungsarchive</translation>
    </message>
    <message>
        <source>--before: not a valid date (YYYY-MM-DD).</source>
        <translation>--before: kein gültiges Datum (JJJJ-MM-TT).</translation>
    </message>
    <message>
        <source>finding sessions to archive</source>
        <translation>Suchen der zu archivierenden Sitzungen</translation>
    </message>
    <message>
        <source>archiving sessions</source>
        <translation>Archivieren von Sitzungen</translation>
    </message>
    <message>
        <source>Session %1 is still running; it cannot be archived.</source>
        <translation>Sitzung %1 läuft noch; sie kann nicht archiviert werden.</translation>
    </message>
    <message>
        <source>Session %1 is already archived (%2).</source>
        <translation>Sitzung %1 ist bereits archiviert (%2).</translation>
    </message>
    <message>
        <source>Session %1 has no samples to archive.</source>
        <translation>Sitzung %1 hat keine Messwerte zum Archivieren.</translation>
    </message>
    <message>
        <source>Writing the archive %1 failed (%2); the samples were left in the database.</source>
        <translation>Das Schreiben des Archivs %1 ist fehlgeschlagen (%2); die Messwerte bleiben in der Datenbank.</translation>
    </message>
    <message>
        <source>%1: cannot be synced: %2</source>
        <translation>%1: kann nicht auf den Datenträger geschrieben werden: %2</translation>
    </message>
    <message>
        <source>%1: cannot be renamed to %2: %3</source>
        <translation>%1: kann nicht in %2 umbenannt werden: %3</translation>
    </message>
    <message>
        <source>%1: the archive read back differs from the database; the samples were left in the database.</source>
        <translation>%1: Das zurückgelesene Archiv weicht von der Datenbank ab; die Messwerte bleiben in der Datenbank.</translation>
    </message>
    <message>
        <source>archiving session samples</source>
        <translation>Archivieren der Messwerte einer Sitzung</translation>
    </message>
    <message>
        <source>Session %1&apos;s samples changed while it was archived; nothing was removed.</source>
        <translation>Die Messwerte der Sitzung %1 haben sich während des Archivierens geändert; nichts wurde entfernt.</translation>
    </message>
    <message>
        <source>restoring sessions</source>
        <translation>Wiederherstellen von Sitzungen</translation>
    </message>
    <message>
        <source>%1 is not a SoftCPM session archive.</source>
        <translation>%1 ist kein SoftCPM-Sitzungsarchiv.</translation>
    </message>
    <message>
        <source>reading the archive</source>
        <translation>Lesen des Archivs</translation>
    </message>
    <message>
        <source>%1 was written by a newer SoftCPM (schema %2); this program knows %3.</source>
        <translation>%1 wurde von einem neueren SoftCPM geschrieben (Schema %2); dieses Programm kennt %3.</translation>
    </message>
    <message>
        <source>%1 holds session %2 of %3 (started %4 on %5), which is not a session of this database; nothing was restored.</source>
        <translation>%1 enthält Sitzung %2 von %3 (begonnen %4 auf %5), die keine Sitzung dieser Datenbank ist; nichts wurde wiederhergestellt.</translation>
    </message>
    <message>
        <source>The samples of session %1 are in the database already; nothing was restored.</source>
        <translation>Die Messwerte der Sitzung %1 sind bereits in der Datenbank; nichts wurde wiederhergestellt.</translation>
    </message>
    <message>
        <source>%1 holds %2 samples in %3 blocks of session %4; the database archived %5 in %6. Nothing was restored.</source>
        <translation>%1 enthält %2 Messwerte in %3 Blöcken der Sitzung %4; die Datenbank hat %5 in %6 archiviert. Nichts wurde wiederhergestellt.</translation>
    </message>
    <message>
        <source>restoring session samples</source>
        <translation>Wiederherstellen der Messwerte einer Sitzung</translation>
    </message>
    <message>
        <source>The samples of session %1 were archived on %2 to %3; restore them first (softcpm-cli restore, or Restore on the Sessions page).</source>
        <translation>Die Messwerte der Sitzung %1 wurden am %2 nach %3 archiviert; stellen Sie sie zuerst wieder her (softcpm-cli restore oder „Wiederherstellen“ auf der Seite Sitzungen).</translation>
    </message>
    <message>
        <source>reading failed sign-ins</source>
        <translation>Lesen der fehlgeschlagenen Anmeldungen</translation>
    </message>
    <message numerus="yes">
        <source>%n failed sign-in(s) in a row for &quot;%1&quot;: the next attempt is taken in %2 s.</source>
        <translation>
            <numerusform>%n fehlgeschlagene Anmeldung in Folge für „%1“: der nächste Versuch wird in %2 s angenommen.</numerusform>
            <numerusform>%n fehlgeschlagene Anmeldungen in Folge für „%1“: der nächste Versuch wird in %2 s angenommen.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reading failed sign-ins</source>
        <translation>Das Lesen der fehlgeschlagenen Anmeldungen</translation>
    </message>
    <message>
        <source>Clearing failed sign-ins</source>
        <translation>Das Zurücksetzen fehlgeschlagener Anmeldungen</translation>
    </message>
    <message>
        <source>clearing failed sign-ins</source>
        <translation>Zurücksetzen der fehlgeschlagenen Anmeldungen</translation>
    </message>
    <message>
        <source>&quot;%1&quot; has no failed sign-ins on record.</source>
        <translation>Für „%1“ sind keine fehlgeschlagenen Anmeldungen verzeichnet.</translation>
    </message>
    <message>
        <source>adding the failed sign-ins table</source>
        <translation>Hinzufügen der Tabelle der fehlgeschlagenen Anmeldungen</translation>
    </message>
    <message>
        <source>Setting therapy plans</source>
        <translation>Das Festlegen von Therapieplänen</translation>
    </message>
    <message>
        <source>setting the therapy plan</source>
        <translation>Festlegen des Therapieplans</translation>
    </message>
    <message>
        <source>There is no prescription with id %1.</source>
        <translation>Es gibt keine Verordnung mit der ID %1.</translation>
    </message>
    <message>
        <source>reading therapy plans</source>
        <translation>Lesen der Therapiepläne</translation>
    </message>
    <message>
        <source>Therapy plan %1 is not a plan of this session&apos;s patient.</source>
        <translation>Therapieplan %1 ist kein Plan der Patientin/des Patienten dieser Sitzung.</translation>
    </message>
    <message>
        <source>adding therapy plans</source>
        <translation>Hinzufügen der Therapiepläne</translation>
    </message>
    <message>
        <source>%1 must be at least %2 %3, %4 (got %5 %3).</source>
        <translation>%1 muss mindestens %2 %3 betragen, %4 (erhalten: %5 %3).</translation>
    </message>
    <message>
        <source>%1 must be at most %2 %3, %4 (got %5 %3).</source>
        <translation>%1 darf höchstens %2 %3 betragen, %4 (erhalten: %5 %3).</translation>
    </message>
    <message>
        <source>Start lower angle</source>
        <translation>Unterer Startwinkel</translation>
    </message>
    <message>
        <source>Start upper angle</source>
        <translation>Oberer Startwinkel</translation>
    </message>
    <message>
        <source>Start speed</source>
        <translation>Startgeschwindigkeit</translation>
    </message>
    <message>
        <source>Goal lower angle</source>
        <translation>Unterer Zielwinkel</translation>
    </message>
    <message>
        <source>Goal upper angle</source>
        <translation>Oberer Zielwinkel</translation>
    </message>
    <message>
        <source>Goal speed</source>
        <translation>Zielgeschwindigkeit</translation>
    </message>
    <message>
        <source>Range step</source>
        <translation>Bereichsschritt</translation>
    </message>
    <message>
        <source>Speed step</source>
        <translation>Geschwindigkeitsschritt</translation>
    </message>
    <message>
        <source>the prescription&apos;s lower limit</source>
        <translation>die untere Grenze der Verordnung</translation>
    </message>
    <message>
        <source>the prescription&apos;s upper limit</source>
        <translation>die obere Grenze der Verordnung</translation>
    </message>
    <message>
        <source>the prescription&apos;s maximum speed</source>
        <translation>die Höchstgeschwindigkeit der Verordnung</translation>
    </message>
    <message>
        <source>the goal lower angle</source>
        <translation>der untere Zielwinkel</translation>
    </message>
    <message>
        <source>the goal upper angle</source>
        <translation>der obere Zielwinkel</translation>
    </message>
    <message>
        <source>the goal speed</source>
        <translation>die Zielgeschwindigkeit</translation>
    </message>
    <message>
        <source>Start upper angle must be at least %1 ° above the start lower angle (lower %2 °, upper %3 °).</source>
        <translation>Der obere Startwinkel muss mindestens %1 ° über dem unteren Startwinkel liegen (unten %2 °, oben %3 °).</translation>
    </message>
    <message>
        <source>Range step must be more than 0 ° when the goal range is wider than the start range.</source>
        <translation>Der Bereichsschritt muss größer als 0 ° sein, wenn der Zielbereich weiter als der Startbereich ist.</translation>
    </message>
    <message>
        <source>Speed step must be more than 0 °/s when the goal speed is above the start speed.</source>
        <translation>Der Geschwindigkeitsschritt muss größer als 0 °/s sein, wenn die Zielgeschwindigkeit über der Startgeschwindigkeit liegt.</translation>
    </message>
    <message>
        <source>The predicted margins must be finite numbers.</source>
        <translation>Die vorhergesagten Reserven müssen endliche Zahlen sein.</translation>
    </message>
    <message>
        <source>Commissioning</source>
        <translation>Inbetriebnahme</translation>
    </message>
    <message>
        <source>Commissioning entry must be one of %1 (got &quot;%2&quot;).</source>
        <translation>Ein Inbetriebnahme-Eintrag muss einer von %1 sein (erhalten: „%2“).</translation>
    </message>
    <message>
        <source>Audit field</source>
        <translation>Audit-Feld</translation>
    </message>
    <message>
        <source>recording the commissioning</source>
        <translation>Protokollieren der Inbetriebnahme</translation>
    </message>
    <message>
        <source>adding the gain set margins table</source>
        <translation>Hinzufügen der Tabelle der Reserven von Verstärkungssätzen</translation>
    </message>
</context>
<context>
    <name>softcpm::ReplayPlotWindow</name>
    <message>
        <source>Replay: %1</source>
        <translation>Wiedergabe: %1</translation>
    </message>
    <message>
        <source>%1: %2 samples over %3 s (drag to zoom, right click to zoom out)</source>
        <translation>%1: %2 Messwerte über %3 s (Rechteck ziehen zum Vergrößern, Rechtsklick zum Verkleinern)</translation>
    </message>
    <message>
        <source>Angle and reference</source>
        <translation>Winkel und Sollwert</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>Tracking error</source>
        <translation>Folgefehler</translation>
    </message>
    <message>
        <source>Error (deg)</source>
        <translation>Fehler (°)</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>Angle</source>
        <translation>Winkel</translation>
    </message>
    <message>
        <source>Error</source>
        <translation>Fehler</translation>
    </message>
    <message>
        <source>Replayed angle and reference</source>
        <translation>Wiedergegebener Winkel und Sollwert</translation>
    </message>
    <message>
        <source>Replayed tracking error</source>
        <translation>Wiedergegebener Folgefehler</translation>
    </message>
</context>
<context>
    <name>softcpm::RigFactory</name>
    <message>
        <source>This device cannot be identified.</source>
        <translation>Dieses Gerät kann nicht identifiziert werden.</translation>
    </message>
    <message>
        <source>No identified model is stored for this device.</source>
        <translation>Für dieses Gerät ist kein identifiziertes Modell gespeichert.</translation>
    </message>
    <message>
        <source>This factory reads no model files.</source>
        <translation>Diese Fabrik liest keine Modelldateien.</translation>
    </message>
    <message>
        <source>This factory stores no identified model.</source>
        <translation>Diese Fabrik speichert kein identifiziertes Modell.</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionHost</name>
    <message>
        <source>No session is running.</source>
        <translation>Es läuft keine Sitzung.</translation>
    </message>
    <message>
        <source>Changing gains needs the engineer role.</source>
        <translation>Das Ändern von Verstärkungen erfordert die Rolle Ingenieur.</translation>
    </message>
    <message>
        <source>The gain change was applied but not recorded: %1</source>
        <translation>Die Verstärkungsänderung wurde angewendet, aber nicht aufgezeichnet: %1</translation>
    </message>
    <message>
        <source>Recording failed: %1</source>
        <translation>Aufzeichnung fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionProgressPanel</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Idle</source>
        <translation>Inaktiv</translation>
    </message>
    <message>
        <source>Pre-start checks</source>
        <translation>Prüfungen vor dem Start</translation>
    </message>
    <message>
        <source>Moving to the start</source>
        <translation>Fahrt zur Startposition</translation>
    </message>
    <message>
        <source>Running</source>
        <translation>Läuft</translation>
    </message>
    <message>
        <source>Paused</source>
        <translation>Pausiert</translation>
    </message>
    <message>
        <source>Finishing</source>
        <translation>Wird beendet</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Safe stop</source>
        <translation>Sicherheitsstopp</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <source>Session progress</source>
        <translation>Sitzungsfortschritt</translation>
    </message>
    <message>
        <source>State:</source>
        <translation>Status:</translation>
    </message>
    <message>
        <source>Elapsed:</source>
        <translation>Vergangen:</translation>
    </message>
    <message>
        <source>Remaining:</source>
        <translation>Verbleibend:</translation>
    </message>
    <message>
        <source>Cycles:</source>
        <translation>Zyklen:</translation>
    </message>
    <message>
        <source>Range reached:</source>
        <translation>Erreichter Bereich:</translation>
    </message>
    <message>
        <source>Session state</source>
        <translation>Sitzungsstatus</translation>
    </message>
    <message>
        <source>Elapsed time</source>
        <translation>Vergangene Zeit</translation>
    </message>
    <message>
        <source>Remaining time</source>
        <translation>Verbleibende Zeit</translation>
    </message>
    <message>
        <source>Cycles done</source>
        <translation>Abgeschlossene Zyklen</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>Erreichter Bereich</translation>
    </message>
    <message>
        <source>Estimated from the planned session; pauses add to it.</source>
        <translation>Geschätzt aus der geplanten Sitzung; Pausen verlängern sie.</translation>
    </message>
    <message>
        <source>–</source>
        <translation>–</translation>
    </message>
    <message>
        <source>No session</source>
        <translation>Keine Sitzung</translation>
    </message>
    <message>
        <source>Preparing the device</source>
        <translation>Gerät wird vorbereitet</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <source>about %1</source>
        <translation>etwa %1</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 von %2</translation>
    </message>
    <message>
        <source>%1 of about %2</source>
        <translation>%1 von etwa %2</translation>
    </message>
    <message>
        <source>set %1 to %2</source>
        <translation>eingestellt %1 bis %2</translation>
    </message>
    <message>
        <source>%1 to %2 (%3)</source>
        <translation>%1 bis %2 (%3)</translation>
    </message>
    <message>
        <source>not yet (%1)</source>
        <translation>noch nicht (%1)</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionRunner</name>
    <message>
        <source>Device configuration failed: %1</source>
        <translation>Gerätekonfiguration fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Device activation failed: %1</source>
        <translation>Geräteaktivierung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>No session is prepared.</source>
        <translation>Es ist keine Sitzung vorbereitet.</translation>
    </message>
    <message>
        <source>The session cannot be recorded: %1</source>
        <translation>Die Sitzung kann nicht aufgezeichnet werden: %1</translation>
    </message>
    <message>
        <source>The control loop cannot start: %1</source>
        <translation>Der Regelkreis kann nicht starten: %1</translation>
    </message>
    <message>
        <source>The session record could not be closed: %1</source>
        <translation>Der Sitzungseintrag konnte nicht abgeschlossen werden: %1</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionSetupPage</name>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>The session could not start: %1</source>
        <translation>Die Sitzung konnte nicht starten: %1</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Searc&amp;h:</source>
        <translation>Suc&amp;he:</translation>
    </message>
    <message>
        <source>record number or name</source>
        <translation>Aktennummer oder Name</translation>
    </message>
    <message>
        <source>Search patients</source>
        <translation>Patienten suchen</translation>
    </message>
    <message>
        <source>&amp;Patient:</source>
        <translation>&amp;Patient:</translation>
    </message>
    <message>
        <source>The patient on the machine. Without a patient a session may only run on a simulated device (training).</source>
        <translation>Der Patient an der Maschine. Ohne Patient darf eine Sitzung nur an einem simulierten Gerät laufen (Training).</translation>
    </message>
    <message>
        <source>No patient (simulation training)</source>
        <translation>Kein Patient (Simulationstraining)</translation>
    </message>
    <message>
        <source>Joint si&amp;de:</source>
        <translation>Gelenkse&amp;ite:</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <source>Joint side</source>
        <translation>Gelenkseite</translation>
    </message>
    <message>
        <source>CPM motion</source>
        <translation>CPM-Bewegung</translation>
    </message>
    <message>
        <source>&amp;Lower angle:</source>
        <translation>&amp;Unterer Winkel:</translation>
    </message>
    <message>
        <source>&amp;Upper angle:</source>
        <translation>&amp;Oberer Winkel:</translation>
    </message>
    <message>
        <source>&amp;Speed:</source>
        <translation>&amp;Geschwindigkeit:</translation>
    </message>
    <message>
        <source>Pause at lo&amp;wer end:</source>
        <translation>Pause am un&amp;teren Ende:</translation>
    </message>
    <message>
        <source>Pause at upp&amp;er end:</source>
        <translation>Pause am o&amp;beren Ende:</translation>
    </message>
    <message>
        <source>C&amp;ycles:</source>
        <translation>&amp;Zyklen:</translation>
    </message>
    <message>
        <source>Dura&amp;tion:</source>
        <translation>&amp;Dauer:</translation>
    </message>
    <message>
        <source>&amp;Warm-up cycles:</source>
        <translation>&amp;Aufwärmzyklen:</translation>
    </message>
    <message>
        <source>&amp;Rest angle:</source>
        <translation>&amp;Ruhewinkel:</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> deg/s</source>
        <translation> deg/s</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>Lower angle in degrees</source>
        <translation>Unterer Winkel in Grad</translation>
    </message>
    <message>
        <source>Upper angle in degrees</source>
        <translation>Oberer Winkel in Grad</translation>
    </message>
    <message>
        <source>Speed in degrees per second</source>
        <translation>Geschwindigkeit in Grad pro Sekunde</translation>
    </message>
    <message>
        <source>Pause at the lower end in seconds</source>
        <translation>Pause am unteren Ende in Sekunden</translation>
    </message>
    <message>
        <source>Pause at the upper end in seconds</source>
        <translation>Pause am oberen Ende in Sekunden</translation>
    </message>
    <message>
        <source>Run for a number of cycles</source>
        <translation>Für eine Anzahl von Zyklen laufen</translation>
    </message>
    <message>
        <source>Number of cycles</source>
        <translation>Anzahl der Zyklen</translation>
    </message>
    <message>
        <source>Run for a duration</source>
        <translation>Für eine Dauer laufen</translation>
    </message>
    <message>
        <source>Duration in minutes</source>
        <translation>Dauer in Minuten</translation>
    </message>
    <message>
        <source>Warm-up cycles</source>
        <translation>Aufwärmzyklen</translation>
    </message>
    <message>
        <source>Set a rest angle</source>
        <translation>Ruhewinkel festlegen</translation>
    </message>
    <message>
        <source>Rest angle in degrees</source>
        <translation>Ruhewinkel in Grad</translation>
    </message>
    <message>
        <source>Where each cycle turns at the bottom; inside the machine&apos;s range and the prescription.</source>
        <translation>Unterer Umkehrpunkt jedes Zyklus; innerhalb des Maschinenbereichs und der Verordnung.</translation>
    </message>
    <message>
        <source>Where each cycle turns at the top; at least %1 above the lower angle.</source>
        <translation>Oberer Umkehrpunkt jedes Zyklus; mindestens %1 über dem unteren Winkel.</translation>
    </message>
    <message>
        <source>Cruise speed of each stroke, %1–%2 deg/s and at most the prescribed maximum.</source>
        <translation>Fahrgeschwindigkeit jeder Bewegung, %1–%2 deg/s und höchstens das verordnete Maximum.</translation>
    </message>
    <message>
        <source>Rest at the lower end at the start of every cycle, 0–%1 s.</source>
        <translation>Ruhe am unteren Ende zu Beginn jedes Zyklus, 0–%1 s.</translation>
    </message>
    <message>
        <source>Rest at the upper end, 0–%1 s.</source>
        <translation>Ruhe am oberen Ende, 0–%1 s.</translation>
    </message>
    <message>
        <source>Number of cycles, 1–%1.</source>
        <translation>Anzahl der Zyklen, 1–%1.</translation>
    </message>
    <message>
        <source>Run time in minutes; the cycle in progress is completed.</source>
        <translation>Laufzeit in Minuten; der laufende Zyklus wird abgeschlossen.</translation>
    </message>
    <message>
        <source>Cycles over which the range widens from the centre to the full range, 0–%1.</source>
        <translation>Zyklen, in denen sich der Bereich von der Mitte auf den vollen Bereich erweitert, 0–%1.</translation>
    </message>
    <message>
        <source>Where the joint goes before the start and after the end. Unset: 0° (or the nearest allowed angle).</source>
        <translation>Position des Gelenks vor dem Start und nach dem Ende. Nicht gesetzt: 0° (oder der nächste erlaubte Winkel).</translation>
    </message>
    <message>
        <source>Presets of this patient</source>
        <translation>Vorlagen dieses Patienten</translation>
    </message>
    <message>
        <source>Saved presets</source>
        <translation>Gespeicherte Vorlagen</translation>
    </message>
    <message>
        <source>L&amp;oad</source>
        <translation>&amp;Laden</translation>
    </message>
    <message>
        <source>Load the chosen preset</source>
        <translation>Gewählte Vorlage laden</translation>
    </message>
    <message>
        <source>Dele&amp;te</source>
        <translation>Lösch&amp;en</translation>
    </message>
    <message>
        <source>Delete the chosen preset</source>
        <translation>Gewählte Vorlage löschen</translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>Name of the preset to save</source>
        <translation>Name der zu speichernden Vorlage</translation>
    </message>
    <message>
        <source>e.g. week 2, gentle</source>
        <translation>z. B. Woche 2, sanft</translation>
    </message>
    <message>
        <source>Sa&amp;ve preset</source>
        <translation>Vorlage spei&amp;chern</translation>
    </message>
    <message>
        <source>Save the fields as a preset</source>
        <translation>Felder als Vorlage speichern</translation>
    </message>
    <message>
        <source>&amp;Start session</source>
        <translation>&amp;Sitzung starten</translation>
    </message>
    <message>
        <source>Start session</source>
        <translation>Sitzung starten</translation>
    </message>
    <message>
        <source>Setup status</source>
        <translation>Einrichtungsstatus</translation>
    </message>
    <message>
        <source>%1 · %2 · %3 %4</source>
        <translation>%1 · %2 · %3 %4</translation>
    </message>
    <message>
        <source>The patient list could not be read: %1</source>
        <translation>Die Patientenliste konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>The patient&apos;s record could not be read: %1</source>
        <translation>Die Akte des Patienten konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Training on the simulated joint: the machine&apos;s range applies instead of a prescription.</source>
        <translation>Training am simulierten Gelenk: Statt einer Verordnung gilt der Bereich der Maschine.</translation>
    </message>
    <message>
        <source>Choose the patient on the machine.</source>
        <translation>Wählen Sie den Patienten an der Maschine.</translation>
    </message>
    <message>
        <source>Record %1, %2, %3 %4.</source>
        <translation>Akte %1, %2, %3 %4.</translation>
    </message>
    <message>
        <source>Prescription from %1: %2 to %3, at most %4 deg/s, %5 min per session.</source>
        <translation>Verordnung vom %1: %2 bis %3, höchstens %4 deg/s, %5 min pro Sitzung.</translation>
    </message>
    <message>
        <source>No prescription is valid today.</source>
        <translation>Heute ist keine Verordnung gültig.</translation>
    </message>
    <message>
        <source>Log in to start a session.</source>
        <translation>Melden Sie sich an, um eine Sitzung zu starten.</translation>
    </message>
    <message>
        <source>Choose a patient: only a simulated device may run without one (training).</source>
        <translation>Wählen Sie einen Patienten: Nur ein simuliertes Gerät darf ohne Patient laufen (Training).</translation>
    </message>
    <message>
        <source>This patient has no prescription valid today: a clinician must prescribe the range and speed first.</source>
        <translation>Dieser Patient hat heute keine gültige Verordnung: Ein Kliniker muss zuerst Bereich und Geschwindigkeit verordnen.</translation>
    </message>
    <message>
        <source>Lower angle %1 is outside the machine&apos;s range %2 to %3</source>
        <translation>Unterer Winkel %1 liegt außerhalb des Maschinenbereichs %2 bis %3</translation>
    </message>
    <message>
        <source>Lower angle %1 is below the prescription&apos;s %2</source>
        <translation>Unterer Winkel %1 liegt unter dem verordneten Wert %2</translation>
    </message>
    <message>
        <source>Lower angle %1 exceeds the prescription&apos;s upper angle %2</source>
        <translation>Unterer Winkel %1 überschreitet den verordneten oberen Winkel %2</translation>
    </message>
    <message>
        <source>Upper angle %1 is outside the machine&apos;s range %2 to %3</source>
        <translation>Oberer Winkel %1 liegt außerhalb des Maschinenbereichs %2 bis %3</translation>
    </message>
    <message>
        <source>Upper angle %1 exceeds the prescription&apos;s %2</source>
        <translation>Oberer Winkel %1 überschreitet den verordneten Wert %2</translation>
    </message>
    <message>
        <source>Upper angle %1 is below the prescription&apos;s lower angle %2</source>
        <translation>Oberer Winkel %1 liegt unter dem verordneten unteren Winkel %2</translation>
    </message>
    <message>
        <source>Upper angle %1 must be at least %2 above the lower angle %3</source>
        <translation>Oberer Winkel %1 muss mindestens %2 über dem unteren Winkel %3 liegen</translation>
    </message>
    <message>
        <source>Speed must be %1–%2 deg/s</source>
        <translation>Die Geschwindigkeit muss %1–%2 deg/s betragen</translation>
    </message>
    <message>
        <source>Speed %1 deg/s exceeds the prescription&apos;s maximum of %2 deg/s</source>
        <translation>Geschwindigkeit %1 deg/s überschreitet das verordnete Maximum von %2 deg/s</translation>
    </message>
    <message>
        <source>Cycles must be 1–%1</source>
        <translation>Die Zyklen müssen 1–%1 betragen</translation>
    </message>
    <message>
        <source>Duration must be more than 0 and at most %1 min</source>
        <translation>Die Dauer muss größer als 0 und höchstens %1 min sein</translation>
    </message>
    <message>
        <source>Every cycle is a warm-up cycle: the full range is never reached</source>
        <translation>Jeder Zyklus ist ein Aufwärmzyklus: Der volle Bereich wird nie erreicht</translation>
    </message>
    <message>
        <source>Rest angle %1 is outside the machine&apos;s range %2 to %3</source>
        <translation>Ruhewinkel %1 liegt außerhalb des Maschinenbereichs %2 bis %3</translation>
    </message>
    <message>
        <source>Rest angle %1 is outside the prescription&apos;s %2 to %3</source>
        <translation>Ruhewinkel %1 liegt außerhalb des verordneten Bereichs %2 bis %3</translation>
    </message>
    <message>
        <source>Planned %1 exceeds the prescribed %2 min per session</source>
        <translation>Geplante Dauer %1 überschreitet die verordneten %2 min pro Sitzung</translation>
    </message>
    <message>
        <source>fix the fields marked in red.</source>
        <translation>korrigieren Sie die rot markierten Felder.</translation>
    </message>
    <message>
        <source>A session is in progress.</source>
        <translation>Eine Sitzung läuft.</translation>
    </message>
    <message>
        <source>A session is in progress: the settings are read-only.</source>
        <translation>Eine Sitzung läuft: Die Einstellungen sind schreibgeschützt.</translation>
    </message>
    <message numerus="yes">
        <source>%n problem(s) to fix before the start. First: %1</source>
        <translation>
            <numerusform>%n Problem vor dem Start zu beheben. Erstes: %1</numerusform>
            <numerusform>%n Probleme vor dem Start zu beheben. Erstes: %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Ready: %n cycle(s), about %1.</source>
        <translation>
            <numerusform>Bereit: %n Zyklus, etwa %1.</numerusform>
            <numerusform>Bereit: %n Zyklen, etwa %1.</numerusform>
        </translation>
    </message>
    <message>
        <source>Training without a patient (simulated joint).</source>
        <translation>Training ohne Patient (simuliertes Gelenk).</translation>
    </message>
    <message>
        <source>Note: %1.</source>
        <translation>Hinweis: %1.</translation>
    </message>
    <message>
        <source>Start the session with these settings.</source>
        <translation>Sitzung mit diesen Einstellungen starten.</translation>
    </message>
    <message>
        <source>The session could not start: another one is running.</source>
        <translation>Die Sitzung konnte nicht starten: Eine andere läuft bereits.</translation>
    </message>
    <message>
        <source>The presets could not be read: %1</source>
        <translation>Die Vorlagen konnten nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Preset name: 1–100 characters.</source>
        <translation>Vorlagenname: 1–100 Zeichen.</translation>
    </message>
    <message>
        <source>The preset was not saved: %1</source>
        <translation>Die Vorlage wurde nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Preset “%1” saved.</source>
        <translation>Vorlage „%1“ gespeichert.</translation>
    </message>
    <message>
        <source>Preset “%1” loaded.</source>
        <translation>Vorlage „%1“ geladen.</translation>
    </message>
    <message>
        <source>The preset no longer exists.</source>
        <translation>Die Vorlage existiert nicht mehr.</translation>
    </message>
    <message>
        <source>The preset could not be read: %1</source>
        <translation>Die Vorlage konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>The preset was not deleted: %1</source>
        <translation>Die Vorlage wurde nicht gelöscht: %1</translation>
    </message>
    <message>
        <source>Preset “%1” deleted.</source>
        <translation>Vorlage „%1“ gelöscht.</translation>
    </message>
    <message>
        <source>Therapy plan</source>
        <translation>Therapieplan</translation>
    </message>
    <message>
        <source>Use the plan&apos;s &amp;proposal</source>
        <translation>&amp;Vorschlag des Plans übernehmen</translation>
    </message>
    <message>
        <source>Put the plan&apos;s proposed range and speed into the fields</source>
        <translation>Den vom Plan vorgeschlagenen Bereich und die Geschwindigkeit in die Felder übernehmen</translation>
    </message>
    <message>
        <source>The range and speed the plan proposes for this session, from the last session&apos;s recorded results. Start records the proposal and what you accepted.</source>
        <translation>Bereich und Geschwindigkeit, die der Plan für diese Sitzung vorschlägt, aus den aufgezeichneten Ergebnissen der letzten Sitzung. Start speichert den Vorschlag und das, was Sie übernommen haben.</translation>
    </message>
    <message>
        <source>The therapy plan could not be read: %1</source>
        <translation>Der Therapieplan konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>the first session of the plan: its start settings</source>
        <translation>die erste Sitzung des Plans: seine Starteinstellungen</translation>
    </message>
    <message>
        <source>widened from the range session %1 reached</source>
        <translation>erweitert ab dem Bereich, den Sitzung %1 erreicht hat</translation>
    </message>
    <message>
        <source>the goal is reached: its settings again</source>
        <translation>das Ziel ist erreicht: seine Einstellungen erneut</translation>
    </message>
    <message>
        <source>reverse on load</source>
        <translation>Umkehr bei Last</translation>
    </message>
    <message>
        <source>a patient stop</source>
        <translation>ein Patientenstopp</translation>
    </message>
    <message>
        <source>it did not complete</source>
        <translation>sie wurde nicht abgeschlossen</translation>
    </message>
    <message>
        <source>held at the settings of session %1 (%2)</source>
        <translation>auf den Einstellungen von Sitzung %1 gehalten (%2)</translation>
    </message>
    <message>
        <source>Plan step %1 of %2: range %3 to %4, %5 deg/s; %6.</source>
        <translation>Planschritt %1 von %2: Bereich %3 bis %4, %5 °/s; %6.</translation>
    </message>
    <message>
        <source>The fields hold the proposal: Start accepts it.</source>
        <translation>Die Felder enthalten den Vorschlag: Start übernimmt ihn.</translation>
    </message>
    <message>
        <source>Changed from the proposal: Start records the change with the proposal in the audit log.</source>
        <translation>Vom Vorschlag abgewichen: Start speichert die Änderung mit dem Vorschlag im Prüfprotokoll.</translation>
    </message>
    <message>
        <source>Pause at the lower end must be %1–%2 s</source>
        <translation>Die Pause am unteren Ende muss %1–%2 s betragen</translation>
    </message>
    <message>
        <source>Pause at the upper end must be %1–%2 s</source>
        <translation>Die Pause am oberen Ende muss %1–%2 s betragen</translation>
    </message>
    <message>
        <source>Warm-up must be %1–%2 cycles</source>
        <translation>Das Aufwärmen muss %1–%2 Zyklen betragen</translation>
    </message>
    <message>
        <source>This machine&apos;s range limit %1 is outside %2 to %3</source>
        <translation>Die Bereichsgrenze dieser Maschine %1 liegt außerhalb von %2 bis %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s lower angle %1 is outside this machine&apos;s range %2 to %3</source>
        <translation>Der verordnete untere Winkel %1 liegt außerhalb des Bereichs dieser Maschine %2 bis %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s range %1 to %2 is narrower than %3</source>
        <translation>Der verordnete Bereich %1 bis %2 ist schmaler als %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s upper angle %1 is outside this machine&apos;s range %2 to %3</source>
        <translation>Der verordnete obere Winkel %1 liegt außerhalb des Bereichs dieser Maschine %2 bis %3</translation>
    </message>
    <message>
        <source>The prescription&apos;s maximum speed %1 deg/s is outside %2–%3 deg/s</source>
        <translation>Die verordnete Höchstgeschwindigkeit %1 deg/s liegt außerhalb von %2–%3 deg/s</translation>
    </message>
    <message>
        <source>The session settings are invalid: %1</source>
        <translation>Die Sitzungseinstellungen sind ungültig: %1</translation>
    </message>
</context>
<context>
    <name>softcpm::SessionsPage</name>
    <message>
        <source>&amp;Sessions</source>
        <translation>&amp;Sitzungen</translation>
    </message>
    <message>
        <source>P&amp;rogress</source>
        <translation>&amp;Verlauf</translation>
    </message>
    <message>
        <source>Show recent sessions of &amp;all patients</source>
        <translation>Letzte Sitzungen &amp;aller Patienten zeigen</translation>
    </message>
    <message>
        <source>Show recent sessions of all patients</source>
        <translation>Letzte Sitzungen aller Patienten zeigen</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Beginn</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Regler</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Range reached</source>
        <translation>Erreichter Bereich</translation>
    </message>
    <message>
        <source>RMS error</source>
        <translation>RMS-Fehler</translation>
    </message>
    <message>
        <source>Recorded sessions</source>
        <translation>Aufgezeichnete Sitzungen</translation>
    </message>
    <message>
        <source>&amp;Export CSV/JSON…</source>
        <translation>&amp;Export CSV/JSON…</translation>
    </message>
    <message>
        <source>Export the session as CSV and JSON</source>
        <translation>Sitzung als CSV und JSON exportieren</translation>
    </message>
    <message>
        <source>Writes samples.csv, events.csv and session.json</source>
        <translation>Schreibt samples.csv, events.csv und session.json</translation>
    </message>
    <message>
        <source>PDF re&amp;port…</source>
        <translation>PDF-Be&amp;richt…</translation>
    </message>
    <message>
        <source>Write the session&apos;s PDF report</source>
        <translation>PDF-Bericht der Sitzung schreiben</translation>
    </message>
    <message>
        <source>&amp;Import CSV for replay…</source>
        <translation>CSV zur &amp;Wiedergabe importieren…</translation>
    </message>
    <message>
        <source>Import a samples CSV for replay</source>
        <translation>Messwert-CSV zur Wiedergabe importieren</translation>
    </message>
    <message>
        <source>Working</source>
        <translation>In Arbeit</translation>
    </message>
    <message>
        <source>Export status</source>
        <translation>Exportstatus</translation>
    </message>
    <message>
        <source>Recent sessions (all patients)</source>
        <translation>Letzte Sitzungen (alle Patienten)</translation>
    </message>
    <message>
        <source>Sessions of %1</source>
        <translation>Sitzungen von %1</translation>
    </message>
    <message>
        <source>training</source>
        <translation>Übung</translation>
    </message>
    <message>
        <source>running</source>
        <translation>läuft</translation>
    </message>
    <message>
        <source>SIM: %1</source>
        <translation>SIM: %1</translation>
    </message>
    <message>
        <source>Simulated joint: no patient was treated</source>
        <translation>Simuliertes Gelenk: Es wurde kein Patient behandelt</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>abgeschlossen</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>gestoppt</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>unterbrochen</translation>
    </message>
    <message>
        <source>The program ended while this session was recorded</source>
        <translation>Das Programm endete während der Aufzeichnung dieser Sitzung</translation>
    </message>
    <message>
        <source>Ended in the safe state (fault or emergency stop)</source>
        <translation>Im sicheren Zustand beendet (Fehler oder Not-Halt)</translation>
    </message>
    <message>
        <source>%1° (%2° to %3°)</source>
        <translation>%1° (%2° bis %3°)</translation>
    </message>
    <message>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <source>Export session %1 into</source>
        <translation>Sitzung %1 exportieren nach</translation>
    </message>
    <message>
        <source>Exporting session %1…</source>
        <translation>Sitzung %1 wird exportiert…</translation>
    </message>
    <message>
        <source>PDF report of session %1</source>
        <translation>PDF-Bericht der Sitzung %1</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>PDF-Dateien (*.pdf)</translation>
    </message>
    <message>
        <source>Writing the report of session %1…</source>
        <translation>Bericht der Sitzung %1 wird geschrieben…</translation>
    </message>
    <message>
        <source>Report of session %1 written to %2.</source>
        <translation>Bericht der Sitzung %1 gespeichert unter %2.</translation>
    </message>
    <message>
        <source>Samples CSV to replay</source>
        <translation>Messwert-CSV zur Wiedergabe</translation>
    </message>
    <message>
        <source>CSV files (*.csv);;All files (*)</source>
        <translation>CSV-Dateien (*.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Reading %1…</source>
        <translation>%1 wird gelesen…</translation>
    </message>
    <message>
        <source>%1: %2 samples opened for replay.</source>
        <translation>%1: %2 Messwerte zur Wiedergabe geöffnet.</translation>
    </message>
    <message>
        <source>%1 (simulated)</source>
        <translation>%1 (simuliert)</translation>
    </message>
    <message>
        <source>Session time in the simulation; wall clock %1</source>
        <translation>Sitzungszeit in der Simulation; Uhrzeit %1</translation>
    </message>
    <message numerus="yes">
        <source>Session %1 exported to %2 without %n damaged sample block(s): %3</source>
        <translation>
            <numerusform>Sitzung %1 nach %2 exportiert, ohne %n beschädigten Messwertblock: %3</numerusform>
            <numerusform>Sitzung %1 nach %2 exportiert, ohne %n beschädigte Messwertblöcke: %3</numerusform>
        </translation>
    </message>
    <message>
        <source>Session %1 exported to %2 (samples.csv, events.csv, session.json, session.h5).</source>
        <translation>Sitzung %1 nach %2 exportiert (samples.csv, events.csv, session.json, session.h5).</translation>
    </message>
    <message>
        <source>Ar&amp;chive older…</source>
        <translation>Ältere ar&amp;chivieren…</translation>
    </message>
    <message>
        <source>Archive the samples of older sessions</source>
        <translation>Die Messwerte älterer Sitzungen archivieren</translation>
    </message>
    <message>
        <source>Moves the samples of sessions started before a date into one archive file each; the sessions, metrics and events stay</source>
        <translation>Verschiebt die Messwerte der vor einem Datum begonnenen Sitzungen in je eine Archivdatei; Sitzungen, Kennwerte und Ereignisse bleiben</translation>
    </message>
    <message>
        <source>Res&amp;tore…</source>
        <translation>Wieder&amp;herstellen…</translation>
    </message>
    <message>
        <source>Restore a session&apos;s samples from its archive file</source>
        <translation>Die Messwerte einer Sitzung aus ihrer Archivdatei wiederherstellen</translation>
    </message>
    <message>
        <source>%1, archived</source>
        <translation>%1, archiviert</translation>
    </message>
    <message>
        <source>The samples are in %1 (archived %2); Restore puts them back</source>
        <translation>Die Messwerte sind in %1 (archiviert %2); „Wiederherstellen“ holt sie zurück</translation>
    </message>
    <message>
        <source>Archiving sessions needs the administrator role.</source>
        <translation>Das Archivieren von Sitzungen erfordert die Rolle Administrator.</translation>
    </message>
    <message>
        <source>Archive older sessions</source>
        <translation>Ältere Sitzungen archivieren</translation>
    </message>
    <message>
        <source>Sessions started &amp;before:</source>
        <translation>Sitzungen begonnen &amp;vor:</translation>
    </message>
    <message>
        <source>Archive folder</source>
        <translation>Archivordner</translation>
    </message>
    <message>
        <source>Archive: the date %1 is in the future (today or earlier).</source>
        <translation>Archivieren: Das Datum %1 liegt in der Zukunft (heute oder früher).</translation>
    </message>
    <message numerus="yes">
        <source>Move the samples of %n session(s) started before %1 into %2? The sessions, their metrics and events stay in the records.</source>
        <translation>
            <numerusform>Die Messwerte von %n vor dem %1 begonnenen Sitzung nach %2 verschieben? Die Sitzung, ihre Kennwerte und Ereignisse bleiben in den Akten.</numerusform>
            <numerusform>Die Messwerte von %n vor dem %1 begonnenen Sitzungen nach %2 verschieben? Die Sitzungen, ihre Kennwerte und Ereignisse bleiben in den Akten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Archiving sessions started before %1…</source>
        <translation>Archivieren der vor dem %1 begonnenen Sitzungen…</translation>
    </message>
    <message>
        <source>Archiving session %1 (%2 of %3)…</source>
        <translation>Sitzung %1 wird archiviert (%2 von %3)…</translation>
    </message>
    <message numerus="yes">
        <source>%n session(s) archived to %1.</source>
        <translation>
            <numerusform>%n Sitzung nach %1 archiviert.</numerusform>
            <numerusform>%n Sitzungen nach %1 archiviert.</numerusform>
        </translation>
    </message>
    <message>
        <source>Restoring sessions needs the administrator role.</source>
        <translation>Das Wiederherstellen von Sitzungen erfordert die Rolle Administrator.</translation>
    </message>
    <message>
        <source>Session archive to restore</source>
        <translation>Wiederherzustellendes Sitzungsarchiv</translation>
    </message>
    <message>
        <source>SoftCPM archives (*%1);;All files (*)</source>
        <translation>SoftCPM-Archive (*%1);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Restoring %1…</source>
        <translation>%1 wird wiederhergestellt…</translation>
    </message>
    <message>
        <source>The samples of session %1 were restored from %2.</source>
        <translation>Die Messwerte der Sitzung %1 wurden aus %2 wiederhergestellt.</translation>
    </message>
</context>
<context>
    <name>softcpm::SettingsDialog</name>
    <message>
        <source>Language: the translation for %1 is missing.</source>
        <translation>Sprache: Die Übersetzung für %1 fehlt.</translation>
    </message>
    <message>
        <source>Records database file</source>
        <translation>Datei der Aktendatenbank</translation>
    </message>
    <message>
        <source>SQLite databases (*.sqlite *.db);;All files (*)</source>
        <translation>SQLite-Datenbanken (*.sqlite *.db);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Device config file</source>
        <translation>Gerätekonfigurationsdatei</translation>
    </message>
    <message>
        <source>JSON files (*.json);;All files (*)</source>
        <translation>JSON-Dateien (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>Interface language</source>
        <translation>Sprache der Oberfläche</translation>
    </message>
    <message>
        <source>Switches at once and is remembered</source>
        <translation>Wechselt sofort und wird gespeichert</translation>
    </message>
    <message>
        <source>Records database</source>
        <translation>Aktendatenbank</translation>
    </message>
    <message>
        <source>&amp;SQLite file on this computer</source>
        <translation>S&amp;QLite-Datei auf diesem Rechner</translation>
    </message>
    <message>
        <source>SQLite file on this computer</source>
        <translation>SQLite-Datei auf diesem Rechner</translation>
    </message>
    <message>
        <source>PostgreSQL server</source>
        <translation>PostgreSQL-Server</translation>
    </message>
    <message>
        <source>&amp;File:</source>
        <translation>&amp;Datei:</translation>
    </message>
    <message>
        <source>SQLite database file</source>
        <translation>SQLite-Datenbankdatei</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>D&amp;urchsuchen…</translation>
    </message>
    <message>
        <source>Choose the SQLite database file</source>
        <translation>SQLite-Datenbankdatei wählen</translation>
    </message>
    <message>
        <source>&amp;Host:</source>
        <translation>&amp;Host:</translation>
    </message>
    <message>
        <source>PostgreSQL host</source>
        <translation>PostgreSQL-Host</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>P&amp;ort:</translation>
    </message>
    <message>
        <source>PostgreSQL port</source>
        <translation>PostgreSQL-Port</translation>
    </message>
    <message>
        <source>1 to 65535 (PostgreSQL&apos;s default: 5432)</source>
        <translation>1 bis 65535 (Standard von PostgreSQL: 5432)</translation>
    </message>
    <message>
        <source>&amp;Database:</source>
        <translation>Daten&amp;bank:</translation>
    </message>
    <message>
        <source>PostgreSQL database name</source>
        <translation>Name der PostgreSQL-Datenbank</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>B&amp;enutzer:</translation>
    </message>
    <message>
        <source>PostgreSQL user</source>
        <translation>PostgreSQL-Benutzer</translation>
    </message>
    <message>
        <source>A change of the database takes effect at the next start of SoftCPM.</source>
        <translation>Eine geänderte Datenbank wird beim nächsten Start von SoftCPM verwendet.</translation>
    </message>
    <message>
        <source>Security</source>
        <translation>Sicherheit</translation>
    </message>
    <message>
        <source>Automatic logoff &amp;after:</source>
        <translation>Automatische Abmeldung &amp;nach:</translation>
    </message>
    <message>
        <source> min</source>
        <translation> min</translation>
    </message>
    <message>
        <source>never</source>
        <translation>nie</translation>
    </message>
    <message>
        <source>Automatic logoff after minutes of inactivity</source>
        <translation>Automatische Abmeldung nach Minuten ohne Eingabe</translation>
    </message>
    <message>
        <source>0 to %1 minutes without input; 0: never</source>
        <translation>0 bis %1 Minuten ohne Eingabe; 0: nie</translation>
    </message>
    <message>
        <source>Device (engineers)</source>
        <translation>Gerät (Techniker)</translation>
    </message>
    <message>
        <source>D&amp;evice:</source>
        <translation>&amp;Gerät:</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <source>sim, modbus://HOST:PORT or comedi:/dev/comediN</source>
        <translation>sim, modbus://HOST:PORT oder comedi:/dev/comediN</translation>
    </message>
    <message>
        <source>&amp;Config file:</source>
        <translation>&amp;Konfigurationsdatei:</translation>
    </message>
    <message>
        <source>default</source>
        <translation>Standard</translation>
    </message>
    <message>
        <source>Choose the device config file</source>
        <translation>Gerätekonfigurationsdatei wählen</translation>
    </message>
    <message>
        <source>A new device is used at once when no session runs, otherwise at the next start. A new config file is used at the next start.</source>
        <translation>Ein neues Gerät wird sofort verwendet, wenn keine Sitzung läuft, sonst beim nächsten Start. Eine neue Konfigurationsdatei wird beim nächsten Start verwendet.</translation>
    </message>
    <message>
        <source>The stored database location is invalid: %1</source>
        <translation>Der gespeicherte Datenbankort ist ungültig: %1</translation>
    </message>
    <message>
        <source>Database file: give the path of the SQLite file.</source>
        <translation>Datenbankdatei: Bitte den Pfad der SQLite-Datei angeben.</translation>
    </message>
    <message>
        <source>Host: give the PostgreSQL server&apos;s host name or address.</source>
        <translation>Host: Bitte Hostnamen oder Adresse des PostgreSQL-Servers angeben.</translation>
    </message>
    <message>
        <source>Database: give the name of the PostgreSQL database.</source>
        <translation>Datenbank: Bitte den Namen der PostgreSQL-Datenbank angeben.</translation>
    </message>
    <message>
        <source>User: give the PostgreSQL user name.</source>
        <translation>Benutzer: Bitte den PostgreSQL-Benutzernamen angeben.</translation>
    </message>
    <message>
        <source>Automatic logoff: %1 min is outside 0 to %2 min.</source>
        <translation>Automatische Abmeldung: %1 min liegt außerhalb von 0 bis %2 min.</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>Gerät: %1</translation>
    </message>
    <message>
        <source>Device switched to %1.</source>
        <translation>Gerät gewechselt zu %1.</translation>
    </message>
    <message>
        <source>The device %1 is used at the next start (a session runs).</source>
        <translation>Das Gerät %1 wird beim nächsten Start verwendet (eine Sitzung läuft).</translation>
    </message>
    <message>
        <source>The settings could not be saved (%1).</source>
        <translation>Die Einstellungen konnten nicht gespeichert werden (%1).</translation>
    </message>
    <message>
        <source>The records database changes at the next start.</source>
        <translation>Die Aktendatenbank wechselt beim nächsten Start.</translation>
    </message>
    <message>
        <source>&amp;PostgreSQL server (shared by several stations)</source>
        <translation>&amp;PostgreSQL-Server (von mehreren Stationen gemeinsam genutzt)</translation>
    </message>
    <message>
        <source>B&amp;rowse…</source>
        <translation>Durchsu&amp;chen…</translation>
    </message>
    <message>
        <source>The password is not stored here: PostgreSQL takes it from the environment variable PGPASSWORD or from the file ~/.pgpass (readable only by you, chmod 600; one line HOST:PORT:DATABASE:USER:PASSWORD).</source>
        <translation>Das Passwort wird hier nicht gespeichert: PostgreSQL nimmt es aus der Umgebungsvariablen PGPASSWORD oder aus der Datei ~/.pgpass (nur für Sie lesbar, chmod 600; eine Zeile HOST:PORT:DATENBANK:BENUTZER:PASSWORT).</translation>
    </message>
</context>
<context>
    <name>softcpm::TherapyPlanDialog</name>
    <message>
        <source>Therapy plan</source>
        <translation>Therapieplan</translation>
    </message>
    <message>
        <source>Prescription from %1: %2 to %3 °, at most %4 °/s. The plan proposes each session&apos;s range and speed from the last session&apos;s results, inside it.</source>
        <translation>Verordnung vom %1: %2 bis %3 °, höchstens %4 °/s. Der Plan schlägt Bereich und Geschwindigkeit jeder Sitzung aus den Ergebnissen der letzten Sitzung vor, innerhalb der Verordnung.</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <source>Start &amp;lower angle:</source>
        <translation>Unterer Start&amp;winkel:</translation>
    </message>
    <message>
        <source>Start &amp;upper angle:</source>
        <translation>Oberer St&amp;artwinkel:</translation>
    </message>
    <message>
        <source>Start &amp;speed:</source>
        <translation>&amp;Startgeschwindigkeit:</translation>
    </message>
    <message>
        <source>&amp;Goal lower angle:</source>
        <translation>Unterer &amp;Zielwinkel:</translation>
    </message>
    <message>
        <source>Goal upp&amp;er angle:</source>
        <translation>Oberer Zielw&amp;inkel:</translation>
    </message>
    <message>
        <source>Goal spee&amp;d:</source>
        <translation>Zielgeschwin&amp;digkeit:</translation>
    </message>
    <message>
        <source>&amp;Range step (each end, per session):</source>
        <translation>&amp;Bereichsschritt (je Ende, pro Sitzung):</translation>
    </message>
    <message>
        <source>Speed ste&amp;p (per session):</source>
        <translation>Geschwindigkeitss&amp;chritt (pro Sitzung):</translation>
    </message>
    <message>
        <source>Hold after a re&amp;verse on load</source>
        <translation>Nach einer &amp;Umkehr bei Last halten</translation>
    </message>
    <message>
        <source>Hold after a patient s&amp;top</source>
        <translation>Nach einem Patientens&amp;topp halten</translation>
    </message>
    <message>
        <source>Hold after a session that did &amp;not complete</source>
        <translation>Nach einer &amp;nicht abgeschlossenen Sitzung halten</translation>
    </message>
</context>
<context>
    <name>softcpm::TrainingPanel</name>
    <message>
        <source>torque pulse ended</source>
        <translation>Drehmomentimpuls beendet</translation>
    </message>
    <message>
        <source>patient released the stop button</source>
        <translation>Patient hat die Stopptaste losgelassen</translation>
    </message>
    <message>
        <source>simulated patient for the next session: %1</source>
        <translation>simulierter Patient für die nächste Sitzung: %1</translation>
    </message>
    <message>
        <source>session started (simulated patient: %1)</source>
        <translation>Sitzung gestartet (simulierter Patient: %1)</translation>
    </message>
    <message>
        <source>session ended</source>
        <translation>Sitzung beendet</translation>
    </message>
    <message>
        <source>typical limb</source>
        <translation>typische Extremität</translation>
    </message>
    <message>
        <source>light limb</source>
        <translation>leichte Extremität</translation>
    </message>
    <message>
        <source>heavy limb</source>
        <translation>schwere Extremität</translation>
    </message>
    <message>
        <source>stiff joint</source>
        <translation>steifes Gelenk</translation>
    </message>
    <message>
        <source>spastic (bursts)</source>
        <translation>spastisch (Schübe)</translation>
    </message>
    <message>
        <source>resisting patient</source>
        <translation>widerstrebender Patient</translation>
    </message>
    <message>
        <source>refused: training injections work only on the simulated device</source>
        <translation>abgelehnt: Trainingseingriffe wirken nur am simulierten Gerät</translation>
    </message>
    <message>
        <source>refused: start a session first</source>
        <translation>abgelehnt: Starten Sie zuerst eine Sitzung</translation>
    </message>
    <message>
        <source>torque pulse %1 N·m for %2 s</source>
        <translation>Drehmomentimpuls %1 N·m für %2 s</translation>
    </message>
    <message>
        <source>angle sensor offset by %1 deg</source>
        <translation>Winkelsensor um %1 deg versetzt</translation>
    </message>
    <message>
        <source>refused: %1 could not be injected</source>
        <translation>abgelehnt: %1 konnte nicht eingespeist werden</translation>
    </message>
    <message>
        <source>state %1 → %2</source>
        <translation>Zustand %1 → %2</translation>
    </message>
    <message>
        <source>fault %1 (value %2, limit %3)</source>
        <translation>Fehler %1 (Wert %2, Grenze %3)</translation>
    </message>
    <message>
        <source>reverse on load: the patient resisted with %1 N·m (threshold %2)</source>
        <translation>Umkehr bei Last: Der Patient leistete %1 N·m Widerstand (Schwelle %2)</translation>
    </message>
    <message>
        <source>patient stop button</source>
        <translation>Patientenstopp-Taste</translation>
    </message>
    <message>
        <source> — %1 s after the injection</source>
        <translation> — %1 s nach dem Eingriff</translation>
    </message>
    <message>
        <source>machine [t = %1 s]: %2</source>
        <translation>Maschine [t = %1 s]: %2</translation>
    </message>
    <message>
        <source>&amp;Disturbance torque pulse</source>
        <translation>Störmoment-&amp;Impuls</translation>
    </message>
    <message>
        <source>Angle sensor &amp;stuck</source>
        <translation>Winkelsensor &amp;eingefroren</translation>
    </message>
    <message>
        <source>Angle sensor &amp;out of range</source>
        <translation>Winkelsensor außerhalb des Be&amp;reichs</translation>
    </message>
    <message>
        <source>Angle sensor o&amp;ffset</source>
        <translation>Winkelsensor-&amp;Offset</translation>
    </message>
    <message>
        <source>&amp;Valve a stuck</source>
        <translation>&amp;Ventil a klemmt</translation>
    </message>
    <message>
        <source>Muscle a &amp;leak</source>
        <translation>&amp;Leck in Muskel a</translation>
    </message>
    <message>
        <source>&amp;Pressure spike</source>
        <translation>&amp;Druckspitze</translation>
    </message>
    <message>
        <source>DA&amp;Q loss (read errors)</source>
        <translation>DA&amp;Q-Ausfall (Lesefehler)</translation>
    </message>
    <message>
        <source>Patient s&amp;top button</source>
        <translation>Patienten&amp;stopp-Taste</translation>
    </message>
    <message>
        <source>&amp;Clear fault</source>
        <translation>Fehler &amp;beheben</translation>
    </message>
    <message>
        <source>the controller rejects the push and keeps tracking; a pulse against the motion beyond the reverse-on-load threshold (3 N·m by default) turns the stroke around.</source>
        <translation>Der Regler weist den Stoß zurück und folgt weiter; ein Impuls gegen die Bewegung über der Lastumkehr-Schwelle (standardmäßig 3 N·m) kehrt die Bewegung um.</translation>
    </message>
    <message>
        <source>the supervisor detects the frozen reading (sensor_stuck) within 0.1 s of the reference moving and stops safely: valves hold, the limb stays put.</source>
        <translation>Die Überwachung erkennt den eingefrorenen Messwert (sensor_stuck) innerhalb von 0,1 s nach Bewegung der Sollgröße und hält sicher an: Ventile halten, die Extremität bleibt stehen.</translation>
    </message>
    <message>
        <source>the supervisor stops safely on the same tick (sensor_out_of_range, within 1 ms): valves hold.</source>
        <translation>Die Überwachung hält im selben Takt sicher an (sensor_out_of_range, innerhalb 1 ms): Ventile halten.</translation>
    </message>
    <message>
        <source>nothing can detect this from the angle alone: the controller follows the wrong reading, so the real joint is off by the offset; the range check stops the session if the reading leaves the prescribed range. Only calibration finds it.</source>
        <translation>Allein am Winkel ist dies nicht erkennbar: Der Regler folgt dem falschen Messwert, daher weicht das reale Gelenk um den Offset ab; die Bereichsprüfung stoppt die Sitzung, wenn der Messwert den verordneten Bereich verlässt. Nur die Kalibrierung findet es.</translation>
    </message>
    <message>
        <source>the measured pressure stops following the command; the supervisor stops safely within 0.3 s (pressure_not_following).</source>
        <translation>Der gemessene Druck folgt dem Sollwert nicht mehr; die Überwachung hält innerhalb von 0,3 s sicher an (pressure_not_following).</translation>
    </message>
    <message>
        <source>muscle a&apos;s pressure falls to half; the supervisor stops safely within 0.3 s (pressure_not_following).</source>
        <translation>Der Druck von Muskel a fällt auf die Hälfte; die Überwachung hält innerhalb von 0,3 s sicher an (pressure_not_following).</translation>
    </message>
    <message>
        <source>the supervisor stops safely on the same tick (pressure_limit): both valves are equalised at p0.</source>
        <translation>Die Überwachung hält im selben Takt sicher an (pressure_limit): Beide Ventile werden auf p0 ausgeglichen.</translation>
    </message>
    <message>
        <source>three failed reads in a row (3 ms): the supervisor stops safely (device_read_error) and the valves hold their last commands.</source>
        <translation>Drei fehlgeschlagene Lesevorgänge in Folge (3 ms): Die Überwachung hält sicher an (device_read_error), die Ventile halten ihre letzten Befehle.</translation>
    </message>
    <message>
        <source>the session stops (or reverses, as set for this session) at once.</source>
        <translation>Die Sitzung stoppt sofort (oder kehrt um, wie für diese Sitzung eingestellt).</translation>
    </message>
    <message>
        <source>the device works normally again; a safe stop stays until acknowledged.</source>
        <translation>Das Gerät arbeitet wieder normal; ein sicherer Halt bleibt bis zur Quittierung bestehen.</translation>
    </message>
    <message>
        <source>Training mode needs the simulated device: start SoftCPM in simulation to practise the safety reactions.</source>
        <translation>Der Trainingsmodus braucht das simulierte Gerät: Starten Sie SoftCPM in der Simulation, um die Sicherheitsreaktionen zu üben.</translation>
    </message>
    <message>
        <source>Simulated &amp;patient (next session):</source>
        <translation>Simulierter &amp;Patient (nächste Sitzung):</translation>
    </message>
    <message>
        <source>Simulated patient</source>
        <translation>Simulierter Patient</translation>
    </message>
    <message>
        <source>A light limb (60 % of the reference mass): the controller still tracks.</source>
        <translation>Eine leichte Extremität (60 % der Referenzmasse): Der Regler folgt weiterhin.</translation>
    </message>
    <message>
        <source>A heavy limb (160 %): more pressure difference to hold it; still tracked.</source>
        <translation>Eine schwere Extremität (160 %): mehr Druckdifferenz zum Halten; Nachführung weiterhin gut.</translation>
    </message>
    <message>
        <source>A stiff joint: much more friction and damping; tracking lags a little.</source>
        <translation>Ein steifes Gelenk: viel mehr Reibung und Dämpfung; die Nachführung hinkt etwas hinterher.</translation>
    </message>
    <message>
        <source>Spastic bursts push the limb down for 1.5 s every 6 s; watch the error and the controller&apos;s reaction.</source>
        <translation>Spastische Schübe drücken die Extremität alle 6 s für 1,5 s nach unten; beobachten Sie den Fehler und die Reaktion des Reglers.</translation>
    </message>
    <message>
        <source>The patient holds the limb down: upward strokes trigger reverse-on-load.</source>
        <translation>Der Patient hält die Extremität unten: Aufwärtsbewegungen lösen die Lastumkehr aus.</translation>
    </message>
    <message>
        <source>The reference limb of the simulator.</source>
        <translation>Die Referenzextremität des Simulators.</translation>
    </message>
    <message>
        <source>Inject during the run</source>
        <translation>Während des Laufs einspeisen</translation>
    </message>
    <message>
        <source>Pulse &amp;torque:</source>
        <translation>Impuls-Dreh&amp;moment:</translation>
    </message>
    <message>
        <source>Pulse torque</source>
        <translation>Impuls-Drehmoment</translation>
    </message>
    <message>
        <source>Positive raises the limb; -10 to 10 N·m.</source>
        <translation>Positiv hebt die Extremität an; -10 bis 10 N·m.</translation>
    </message>
    <message>
        <source>Pulse d&amp;uration:</source>
        <translation>Impulsda&amp;uer:</translation>
    </message>
    <message>
        <source>Pulse duration</source>
        <translation>Impulsdauer</translation>
    </message>
    <message>
        <source>Angle off&amp;set:</source>
        <translation>Winkel-O&amp;ffset:</translation>
    </message>
    <message>
        <source>Angle offset</source>
        <translation>Winkel-Offset</translation>
    </message>
    <message>
        <source>Expected: %1</source>
        <translation>Erwartet: %1</translation>
    </message>
    <message>
        <source>What was injected and what the machine did:</source>
        <translation>Was eingespeist wurde und was die Maschine tat:</translation>
    </message>
    <message>
        <source>Training log</source>
        <translation>Trainingsprotokoll</translation>
    </message>
    <message>
        <source>injected [t = %1 s]: %2. Expected: %3</source>
        <translation>eingespeist [t = %1 s]: %2. Erwartet: %3</translation>
    </message>
</context>
<context>
    <name>softcpm::TuningPanel</name>
    <message>
        <source>Cannot list the parameters of %1: %2</source>
        <translation>Die Parameter von %1 können nicht aufgelistet werden: %2</translation>
    </message>
    <message>
        <source>Cannot read the gain sets: %1</source>
        <translation>Die Verstärkungssätze können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Changing gains needs the engineer role.</source>
        <translation>Das Ändern von Verstärkungen erfordert die Rolle Ingenieur.</translation>
    </message>
    <message>
        <source>Apply live works only while a session runs; use &quot;Use for next session&quot; instead.</source>
        <translation>Live anwenden geht nur während einer Sitzung; verwenden Sie stattdessen „Für nächste Sitzung verwenden“.</translation>
    </message>
    <message>
        <source>The running session uses the %1 controller; choose %1 to tune it live.</source>
        <translation>Die laufende Sitzung verwendet den Regler %1; wählen Sie %1, um ihn live einzustellen.</translation>
    </message>
    <message>
        <source>Applied live at the next tick: %1.</source>
        <translation>Live angewendet ab dem nächsten Takt: %1.</translation>
    </message>
    <message>
        <source>Cannot change during a session (takes effect with the next session): %1.</source>
        <translation>Während einer Sitzung nicht änderbar (wirkt ab der nächsten Sitzung): %1.</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <source>Nothing to apply: every value equals the one in effect.</source>
        <translation>Nichts anzuwenden: Jeder Wert entspricht dem aktuell wirksamen.</translation>
    </message>
    <message>
        <source>The next session uses these gains, but the audit log could not be written: %1</source>
        <translation>Die nächste Sitzung verwendet diese Verstärkungen, aber das Audit-Protokoll konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <source>The next session uses the %1 controller with these gains (no value changed).</source>
        <translation>Die nächste Sitzung verwendet den Regler %1 mit diesen Verstärkungen (kein Wert geändert).</translation>
    </message>
    <message numerus="yes">
        <source>The next session uses the %1 controller with %n changed value(s).</source>
        <translation>
            <numerusform>Die nächste Sitzung verwendet den Regler %1 mit %n geänderten Wert.</numerusform>
            <numerusform>Die nächste Sitzung verwendet den Regler %1 mit %n geänderten Werten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Reverted to the values in effect.</source>
        <translation>Auf die wirksamen Werte zurückgesetzt.</translation>
    </message>
    <message>
        <source>Default values in the editors; apply them or use them for the next session.</source>
        <translation>Standardwerte in den Eingabefeldern; wenden Sie sie an oder verwenden Sie sie für die nächste Sitzung.</translation>
    </message>
    <message>
        <source>Saving gain sets needs the engineer role.</source>
        <translation>Das Speichern von Verstärkungssätzen erfordert die Rolle Ingenieur.</translation>
    </message>
    <message>
        <source>Gain set name: 1 to 100 characters.</source>
        <translation>Name des Verstärkungssatzes: 1 bis 100 Zeichen.</translation>
    </message>
    <message>
        <source>No records database: gain sets cannot be saved.</source>
        <translation>Keine Aktendatenbank: Verstärkungssätze können nicht gespeichert werden.</translation>
    </message>
    <message>
        <source>Gain set not saved: %1</source>
        <translation>Verstärkungssatz nicht gespeichert: %1</translation>
    </message>
    <message>
        <source>Gain set &quot;%1&quot; saved for %2.</source>
        <translation>Verstärkungssatz „%1“ für %2 gespeichert.</translation>
    </message>
    <message>
        <source>Choose a gain set to load.</source>
        <translation>Wählen Sie einen Verstärkungssatz zum Laden.</translation>
    </message>
    <message>
        <source>There is no %1 gain set &quot;%2&quot;.</source>
        <translation>Es gibt keinen %1-Verstärkungssatz „%2“.</translation>
    </message>
    <message>
        <source>Gain set &quot;%1&quot; loaded; apply it live or use it for the next session.</source>
        <translation>Verstärkungssatz „%1“ geladen; wenden Sie ihn live an oder verwenden Sie ihn für die nächste Sitzung.</translation>
    </message>
    <message>
        <source>Ignored unknown parameters: %1.</source>
        <translation>Unbekannte Parameter ignoriert: %1.</translation>
    </message>
    <message>
        <source>&amp;Controller:</source>
        <translation>&amp;Regler:</translation>
    </message>
    <message>
        <source>Controller kind</source>
        <translation>Reglertyp</translation>
    </message>
    <message>
        <source>Tuning needs the engineer role: log in as an engineer to change gains.</source>
        <translation>Die Einstellung erfordert die Rolle Ingenieur: Melden Sie sich als Ingenieur an, um Verstärkungen zu ändern.</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Allowed range</source>
        <translation>Erlaubter Bereich</translation>
    </message>
    <message>
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <source>Controller parameters</source>
        <translation>Reglerparameter</translation>
    </message>
    <message>
        <source>%1 to %2</source>
        <translation>%1 bis %2</translation>
    </message>
    <message>
        <source>live</source>
        <translation>live</translation>
    </message>
    <message>
        <source>next session</source>
        <translation>nächste Sitzung</translation>
    </message>
    <message>
        <source>Allowed: %1 %2; default %3 %2.</source>
        <translation>Erlaubt: %1 %2; Standard %3 %2.</translation>
    </message>
    <message>
        <source>Can be changed live during a session.</source>
        <translation>Kann während einer Sitzung live geändert werden.</translation>
    </message>
    <message>
        <source>Takes effect with the next session only.</source>
        <translation>Wirkt erst ab der nächsten Sitzung.</translation>
    </message>
    <message>
        <source>Source: %1</source>
        <translation>Quelle: %1</translation>
    </message>
    <message>
        <source>&amp;Apply live</source>
        <translation>Live an&amp;wenden</translation>
    </message>
    <message>
        <source>Sends the changed live parameters to the running session; each takes effect at the next 1 ms tick and is recorded with your name and the time.</source>
        <translation>Sendet die geänderten Live-Parameter an die laufende Sitzung; jeder wirkt ab dem nächsten 1-ms-Takt und wird mit Ihrem Namen und der Uhrzeit aufgezeichnet.</translation>
    </message>
    <message>
        <source>Apply live</source>
        <translation>Live anwenden</translation>
    </message>
    <message>
        <source>Use for &amp;next session</source>
        <translation>Für &amp;nächste Sitzung verwenden</translation>
    </message>
    <message>
        <source>Use for next session</source>
        <translation>Für nächste Sitzung verwenden</translation>
    </message>
    <message>
        <source>The next session starts with this controller and these values; the change is recorded in the audit log.</source>
        <translation>Die nächste Sitzung startet mit diesem Regler und diesen Werten; die Änderung wird im Audit-Protokoll aufgezeichnet.</translation>
    </message>
    <message>
        <source>&amp;Revert</source>
        <translation>&amp;Zurücksetzen</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Zurücksetzen</translation>
    </message>
    <message>
        <source>Puts the values in effect back into the editors.</source>
        <translation>Übernimmt die wirksamen Werte wieder in die Eingabefelder.</translation>
    </message>
    <message>
        <source>&amp;Defaults</source>
        <translation>Stan&amp;dardwerte</translation>
    </message>
    <message>
        <source>Defaults</source>
        <translation>Standardwerte</translation>
    </message>
    <message>
        <source>Puts the controller&apos;s default values into the editors.</source>
        <translation>Übernimmt die Standardwerte des Reglers in die Eingabefelder.</translation>
    </message>
    <message>
        <source>Gain set &amp;name:</source>
        <translation>Satzna&amp;me:</translation>
    </message>
    <message>
        <source>Gain set name</source>
        <translation>Name des Verstärkungssatzes</translation>
    </message>
    <message>
        <source>1 to 100 characters</source>
        <translation>1 bis 100 Zeichen</translation>
    </message>
    <message>
        <source>&amp;Save gain set</source>
        <translation>Verstärkungssatz &amp;speichern</translation>
    </message>
    <message>
        <source>Save gain set</source>
        <translation>Verstärkungssatz speichern</translation>
    </message>
    <message>
        <source>Sa&amp;ved sets:</source>
        <translation>&amp;Gespeicherte Sätze:</translation>
    </message>
    <message>
        <source>Saved gain sets</source>
        <translation>Gespeicherte Verstärkungssätze</translation>
    </message>
    <message>
        <source>&amp;Load</source>
        <translation>&amp;Laden</translation>
    </message>
    <message>
        <source>Load gain set</source>
        <translation>Verstärkungssatz laden</translation>
    </message>
    <message>
        <source>Tuning status</source>
        <translation>Einstellungsstatus</translation>
    </message>
    <message>
        <source>Predicted margins: no identified model (Commissioning page).</source>
        <translation>Vorhergesagte Reserven: kein identifiziertes Modell (Seite Inbetriebnahme).</translation>
    </message>
    <message>
        <source>Predicted with the identified model: phase margin %1 deg, gain margin %2 dB at %3 Hz%4</source>
        <translation>Mit dem identifizierten Modell vorhergesagt: Phasenreserve %1°, Amplitudenreserve %2 dB bei %3 Hz%4</translation>
    </message>
    <message>
        <source> (below %1 deg: applying asks for confirmation)</source>
        <translation> (unter %1°: Anwenden verlangt eine Bestätigung)</translation>
    </message>
</context>
<context>
    <name>softcpm::UsersPage</name>
    <message>
        <source>Therapist</source>
        <translation>Therapeut</translation>
    </message>
    <message>
        <source>Engineer</source>
        <translation>Techniker</translation>
    </message>
    <message>
        <source>Administrator</source>
        <translation>Administrator</translation>
    </message>
    <message>
        <source>Only administrators manage users. Log in as an administrator to add users, change roles or reset passwords.</source>
        <translation>Nur Administratoren verwalten Benutzer. Bitte als Administrator anmelden, um Benutzer hinzuzufügen, Rollen zu ändern oder Passwörter zurückzusetzen.</translation>
    </message>
    <message>
        <source>Login</source>
        <translation>Anmeldename</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>Vollständiger Name</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <source>Active</source>
        <translation>Aktiv</translation>
    </message>
    <message>
        <source>Users</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <source>Selected user</source>
        <translation>Gewählter Benutzer</translation>
    </message>
    <message>
        <source>R&amp;ole:</source>
        <translation>R&amp;olle:</translation>
    </message>
    <message>
        <source>Role of the selected user</source>
        <translation>Rolle des gewählten Benutzers</translation>
    </message>
    <message>
        <source>&amp;Change role</source>
        <translation>Rolle ä&amp;ndern</translation>
    </message>
    <message>
        <source>Change role</source>
        <translation>Rolle ändern</translation>
    </message>
    <message>
        <source>&amp;Deactivate</source>
        <translation>&amp;Deaktivieren</translation>
    </message>
    <message>
        <source>New pass&amp;word:</source>
        <translation>Neues Pass&amp;wort:</translation>
    </message>
    <message>
        <source>New password of the selected user</source>
        <translation>Neues Passwort des gewählten Benutzers</translation>
    </message>
    <message>
        <source>At least 8 characters</source>
        <translation>Mindestens 8 Zeichen</translation>
    </message>
    <message>
        <source>Rep&amp;eat:</source>
        <translation>Wied&amp;erholen:</translation>
    </message>
    <message>
        <source>New password again</source>
        <translation>Neues Passwort wiederholen</translation>
    </message>
    <message>
        <source>Reset password</source>
        <translation>Passwort zurücksetzen</translation>
    </message>
    <message>
        <source>New user</source>
        <translation>Neuer Benutzer</translation>
    </message>
    <message>
        <source>&amp;Login:</source>
        <translation>&amp;Anmeldename:</translation>
    </message>
    <message>
        <source>1 to 64 characters: letters, digits, dot, underscore, hyphen</source>
        <translation>1 bis 64 Zeichen: Buchstaben, Ziffern, Punkt, Unterstrich, Bindestrich</translation>
    </message>
    <message>
        <source>Full &amp;name:</source>
        <translation>&amp;Vollständiger Name:</translation>
    </message>
    <message>
        <source>Role of the new user</source>
        <translation>Rolle des neuen Benutzers</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Passwort:</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Passwort</translation>
    </message>
    <message>
        <source>Password &amp;again:</source>
        <translation>Passwort wieder&amp;holen:</translation>
    </message>
    <message>
        <source>Password again</source>
        <translation>Passwort wiederholen</translation>
    </message>
    <message>
        <source>Add user</source>
        <translation>Benutzer hinzufügen</translation>
    </message>
    <message>
        <source>User management message</source>
        <translation>Meldung der Benutzerverwaltung</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <source>Log in as an administrator to add users.</source>
        <translation>Bitte als Administrator anmelden, um Benutzer hinzuzufügen.</translation>
    </message>
    <message>
        <source>Password and Password again differ: type the same password twice.</source>
        <translation>Passwort und Wiederholung unterscheiden sich: Bitte zweimal dasselbe Passwort eingeben.</translation>
    </message>
    <message>
        <source>User %1 added.</source>
        <translation>Benutzer %1 hinzugefügt.</translation>
    </message>
    <message>
        <source>%1 is now: %2.</source>
        <translation>%1 ist jetzt: %2.</translation>
    </message>
    <message>
        <source>%1 deactivated: they can no longer log in.</source>
        <translation>%1 deaktiviert: kann sich nicht mehr anmelden.</translation>
    </message>
    <message>
        <source>%1 activated.</source>
        <translation>%1 aktiviert.</translation>
    </message>
    <message>
        <source>New password and Repeat differ: type the same password twice.</source>
        <translation>Neues Passwort und Wiederholung unterscheiden sich: Bitte zweimal dasselbe Passwort eingeben.</translation>
    </message>
    <message>
        <source>Password of %1 reset.</source>
        <translation>Passwort von %1 zurückgesetzt.</translation>
    </message>
    <message>
        <source>Acti&amp;vate</source>
        <translation>A&amp;ktivieren</translation>
    </message>
    <message>
        <source>Re&amp;set password</source>
        <translation>Passwort &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>&amp;Rolle:</translation>
    </message>
    <message>
        <source>Add &amp;user</source>
        <translation>Benutzer hinzu&amp;fügen</translation>
    </message>
    <message>
        <source>Failed sign-ins in a row (from 5 on, each attempt waits longer)</source>
        <translation>Fehlgeschlagene Anmeldungen in Folge (ab 5 wartet jeder Versuch länger)</translation>
    </message>
    <message>
        <source>Failures</source>
        <translation>Fehlversuche</translation>
    </message>
    <message>
        <source>Last failure</source>
        <translation>Letzter Fehlversuch</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>Next attempt waits</source>
        <translation>Nächster Versuch wartet</translation>
    </message>
    <message>
        <source>Failed sign-ins</source>
        <translation>Fehlgeschlagene Anmeldungen</translation>
    </message>
    <message>
        <source>C&amp;lear failures</source>
        <translation>Fehlversuche &amp;löschen</translation>
    </message>
    <message>
        <source>Clear the failed sign-ins of the selected login</source>
        <translation>Die fehlgeschlagenen Anmeldungen des gewählten Logins löschen</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>Select a login in the failed sign-ins list first.</source>
        <translation>Wählen Sie zuerst ein Login in der Liste der fehlgeschlagenen Anmeldungen.</translation>
    </message>
    <message>
        <source>Failed sign-ins of %1 cleared.</source>
        <translation>Fehlgeschlagene Anmeldungen von %1 gelöscht.</translation>
    </message>
</context>
<context>
    <name>softcpm::WhatIfPanel</name>
    <message>
        <source>fewer than %1 samples in the running state (%2): a session&apos;s samples.csv from softcpm-cli session, an export, or a recorded session</source>
        <translation>weniger als %1 Abtastwerte im Zustand Laufend (%2): die samples.csv einer Sitzung aus softcpm-cli session, ein Export oder eine aufgezeichnete Sitzung</translation>
    </message>
    <message>
        <source>the running samples are not evenly spaced at 0.1 to 10 ms</source>
        <translation>die Abtastwerte im Zustand Laufend haben keinen gleichmäßigen Abstand von 0,1 bis 10 ms</translation>
    </message>
    <message>
        <source>Recorded samples</source>
        <translation>Aufgezeichnete Abtastwerte</translation>
    </message>
    <message>
        <source>Samples (*.csv)</source>
        <translation>Abtastwerte (*.csv)</translation>
    </message>
    <message>
        <source>Choose a gain set to replay.</source>
        <translation>Wählen Sie einen Verstärkungssatz zum Abspielen.</translation>
    </message>
    <message>
        <source>#%1 %2, %3, %4 samples</source>
        <translation>#%1 %2, %3, %4 Abtastwerte</translation>
    </message>
    <message>
        <source>Cannot read the sessions: %1</source>
        <translation>Die Sitzungen können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Cannot read the gain sets: %1</source>
        <translation>Die Verstärkungssätze können nicht gelesen werden: %1</translation>
    </message>
    <message>
        <source>Samples not loaded: %1</source>
        <translation>Abtastwerte nicht geladen: %1</translation>
    </message>
    <message>
        <source>Samples not loaded: %1: %2</source>
        <translation>Abtastwerte nicht geladen: %1: %2</translation>
    </message>
    <message>
        <source>No records database is open.</source>
        <translation>Es ist keine Datenbank geöffnet.</translation>
    </message>
    <message>
        <source>Session #%1 not loaded: %2</source>
        <translation>Sitzung #%1 nicht geladen: %2</translation>
    </message>
    <message>
        <source>session #%1</source>
        <translation>Sitzung #%1</translation>
    </message>
    <message>
        <source>Motion loaded; choose a candidate gain set and replay it.</source>
        <translation>Bewegung geladen; wählen Sie einen Kandidaten-Verstärkungssatz und spielen Sie ihn ab.</translation>
    </message>
    <message>
        <source>The what-if replay needs the engineer role.</source>
        <translation>Das Was-wäre-wenn-Abspielen erfordert die Rolle Techniker.</translation>
    </message>
    <message>
        <source>A replay is already running.</source>
        <translation>Ein Abspielen läuft bereits.</translation>
    </message>
    <message>
        <source>Load a recorded session or a samples.csv first.</source>
        <translation>Laden Sie zuerst eine aufgezeichnete Sitzung oder eine samples.csv.</translation>
    </message>
    <message>
        <source>No identified model: the replay runs on the identified plant.</source>
        <translation>Kein identifiziertes Modell: Das Abspielen läuft auf der identifizierten Strecke.</translation>
    </message>
    <message>
        <source>There is no %1 gain set &quot;%2&quot;.</source>
        <translation>Es gibt keinen %1-Verstärkungssatz „%2“.</translation>
    </message>
    <message>
        <source>Replaying %1 on the identified plant...</source>
        <translation>%1 wird auf der identifizierten Strecke abgespielt …</translation>
    </message>
    <message>
        <source>Replay failed: %1</source>
        <translation>Abspielen fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>Replayed %1: RMS error %2 deg on the identified plant against %3 deg recorded. A replay is a simulation of the identified model, not a promise.</source>
        <translation>%1 abgespielt: RMS-Fehler %2° auf der identifizierten Strecke gegenüber %3° aufgezeichnet. Ein Abspielen ist eine Simulation des identifizierten Modells, kein Versprechen.</translation>
    </message>
    <message>
        <source>Recorded &amp;session:</source>
        <translation>Aufgezeichnete &amp;Sitzung:</translation>
    </message>
    <message>
        <source>&amp;Load session</source>
        <translation>Sitzung &amp;laden</translation>
    </message>
    <message>
        <source>samples.&amp;csv...</source>
        <translation>samples.&amp;csv …</translation>
    </message>
    <message>
        <source>The samples.csv of softcpm-cli session or of an export.</source>
        <translation>Die samples.csv von softcpm-cli session oder aus einem Export.</translation>
    </message>
    <message>
        <source>Candidate &amp;gain set:</source>
        <translation>Kandidaten-&amp;Verstärkungssatz:</translation>
    </message>
    <message>
        <source>&amp;Replay</source>
        <translation>&amp;Abspielen</translation>
    </message>
    <message>
        <source>Motion: %1, %2 s of running samples at %3 ms.</source>
        <translation>Bewegung: %1, %2 s laufende Abtastwerte im Abstand von %3 ms.</translation>
    </message>
    <message>
        <source>No motion loaded: choose a recorded session or a samples.csv.</source>
        <translation>Keine Bewegung geladen: Wählen Sie eine aufgezeichnete Sitzung oder eine samples.csv.</translation>
    </message>
    <message>
        <source>Angle (deg)</source>
        <translation>Winkel (°)</translation>
    </message>
    <message>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <source>What-if angles</source>
        <translation>Was-wäre-wenn-Winkel</translation>
    </message>
    <message>
        <source>reference</source>
        <translation>Sollwert</translation>
    </message>
    <message>
        <source>recorded</source>
        <translation>aufgezeichnet</translation>
    </message>
    <message>
        <source>what-if</source>
        <translation>Was-wäre-wenn</translation>
    </message>
    <message>
        <source>what-if: %1</source>
        <translation>Was-wäre-wenn: %1</translation>
    </message>
    <message>
        <source>RMS error (deg)</source>
        <translation>RMS-Fehler (°)</translation>
    </message>
    <message>
        <source>95 % of abs error (deg)</source>
        <translation>95 % des Betragsfehlers (°)</translation>
    </message>
    <message>
        <source>Max abs error (deg)</source>
        <translation>Max. Betragsfehler (°)</translation>
    </message>
    <message>
        <source>Recorded</source>
        <translation>Aufgezeichnet</translation>
    </message>
    <message>
        <source>What-if</source>
        <translation>Was-wäre-wenn</translation>
    </message>
    <message>
        <source>What-if: %1</source>
        <translation>Was-wäre-wenn: %1</translation>
    </message>
    <message>
        <source>What-if figures</source>
        <translation>Was-wäre-wenn-Kennzahlen</translation>
    </message>
</context>
</TS>
