<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show for SoftCPM. -->
<component type="desktop-application">
  <id>org.softcpm.softcpm</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>SoftCPM</name>
  <summary>Control station for pneumatic-muscle CPM rehabilitation machines</summary>
  <description>
    <p>
      SoftCPM runs continuous passive motion (CPM) therapy on a one-joint rehabilitation
      machine driven by two antagonistic pneumatic artificial muscles. It runs an adaptive
      self-tuning fuzzy controller at 1 kHz against a DAQ card, a Modbus TCP device or a
      simulated joint, and keeps patient records and session logs.
    </p>
    <ul>
      <li>Live plots of angle, tracking error and muscle pressures</li>
      <li>Patients, prescriptions, session history, PDF reports and an audit trail</li>
      <li>Users with roles; records in SQLite or a shared PostgreSQL server</li>
      <li>English, German and Traditional Chinese</li>
    </ul>
  </description>
  <launchable type="desktop-id">softcpm.desktop</launchable>
  <url type="homepage">https://softcpm.example.org/</url>
  <developer_name>The SoftCPM authors</developer_name>
  <categories>
    <category>MedicalSoftware</category>
    <category>Science</category>
  </categories>
  <screenshots>
    <screenshot type="default">
      <caption>A CPM session running: angle, error and pressures live</caption>
      <image>https://softcpm.example.org/screenshots/session-running.png</image>
    </screenshot>
  </screenshots>
  <provides>
    <binary>softcpm</binary>
    <binary>softcpm-cli</binary>
    <binary>softcpm-hil</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17"/>
  </releases>
</component>
