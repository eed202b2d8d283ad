#pragma once
// The SQL that creates each table. COLMAP's tables are written exactly as COLMAP 3.8 creates
// them (tests compare PRAGMA table_info against a database made by `colmap database_creator`).
namespace benthic::schema {

inline constexpr const char* kColmapTables = R"SQL(
CREATE TABLE IF NOT EXISTS cameras
   (camera_id            INTEGER  PRIMARY KEY AUTOINCREMENT  NOT NULL,
    model                INTEGER                             NOT NULL,
    width                INTEGER                             NOT NULL,
    height               INTEGER                             NOT NULL,
    params               BLOB,
    prior_focal_length   INTEGER                             NOT NULL);
CREATE TABLE IF NOT EXISTS images
   (image_id   INTEGER  PRIMARY KEY AUTOINCREMENT  NOT NULL,
    name       TEXT                                NOT NULL UNIQUE,
    camera_id  INTEGER                             NOT NULL,
    prior_qw   REAL,
    prior_qx   REAL,
    prior_qy   REAL,
    prior_qz   REAL,
    prior_tx   REAL,
    prior_ty   REAL,
    prior_tz   REAL,
CONSTRAINT image_id_check CHECK(image_id >= 0 and image_id < 2147483647),
FOREIGN KEY(camera_id) REFERENCES cameras(camera_id));
CREATE UNIQUE INDEX IF NOT EXISTS index_name ON images(name);
CREATE TABLE IF NOT EXISTS keypoints
   (image_id  INTEGER  PRIMARY KEY  NOT NULL,
    rows      INTEGER               NOT NULL,
    cols      INTEGER               NOT NULL,
    data      BLOB,
FOREIGN KEY(image_id) REFERENCES images(image_id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS descriptors
   (image_id  INTEGER  PRIMARY KEY  NOT NULL,
    rows      INTEGER               NOT NULL,
    cols      INTEGER               NOT NULL,
    data      BLOB,
FOREIGN KEY(image_id) REFERENCES images(image_id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS matches
   (pair_id  INTEGER  PRIMARY KEY  NOT NULL,
    rows     INTEGER               NOT NULL,
    cols     INTEGER               NOT NULL,
    data     BLOB);
CREATE TABLE IF NOT EXISTS two_view_geometries
   (pair_id  INTEGER  PRIMARY KEY  NOT NULL,
    rows     INTEGER               NOT NULL,
    cols     INTEGER               NOT NULL,
    data     BLOB,
    config   INTEGER               NOT NULL,
    F        BLOB,
    E        BLOB,
    H        BLOB,
    qvec     BLOB,
    tvec     BLOB);
)SQL";

// Version 1 of benthic's own tables.
inline constexpr const char* kBenthicTablesV1 = R"SQL(
CREATE TABLE IF NOT EXISTS benthic_meta
   (key    TEXT  PRIMARY KEY  NOT NULL,
    value  TEXT               NOT NULL);
CREATE TABLE IF NOT EXISTS rigs
   (rig_id      INTEGER  PRIMARY KEY AUTOINCREMENT  NOT NULL,
    name        TEXT                                NOT NULL,
    baseline_m  REAL                                NOT NULL);
CREATE TABLE IF NOT EXISTS rig_cameras
   (rig_id              INTEGER  NOT NULL,
    camera_id           INTEGER  NOT NULL,
    role                TEXT     NOT NULL,
    sensor_from_rig_qw  REAL     NOT NULL,
    sensor_from_rig_qx  REAL     NOT NULL,
    sensor_from_rig_qy  REAL     NOT NULL,
    sensor_from_rig_qz  REAL     NOT NULL,
    sensor_from_rig_tx  REAL     NOT NULL,
    sensor_from_rig_ty  REAL     NOT NULL,
    sensor_from_rig_tz  REAL     NOT NULL,
PRIMARY KEY(rig_id, camera_id),
FOREIGN KEY(rig_id) REFERENCES rigs(rig_id),
FOREIGN KEY(camera_id) REFERENCES cameras(camera_id));
CREATE TABLE IF NOT EXISTS frames
   (frame_id        INTEGER  PRIMARY KEY AUTOINCREMENT  NOT NULL,
    name            TEXT                                NOT NULL,
    timestamp       REAL,
    rig_id          INTEGER,
    left_image_id   INTEGER                             NOT NULL,
    right_image_id  INTEGER,
FOREIGN KEY(rig_id) REFERENCES rigs(rig_id),
FOREIGN KEY(left_image_id) REFERENCES images(image_id),
FOREIGN KEY(right_image_id) REFERENCES images(image_id));
CREATE TABLE IF NOT EXISTS stage_runs
   (run_id           INTEGER  PRIMARY KEY AUTOINCREMENT  NOT NULL,
    stage            TEXT                                NOT NULL,
    started_at       TEXT                                NOT NULL,
    ended_at         TEXT,
    outcome          TEXT                                NOT NULL,
    options_json     TEXT                                NOT NULL,
    inputs_digest    TEXT                                NOT NULL,
    benthic_version  TEXT                                NOT NULL,
    message          TEXT);
)SQL";

// Version 2 adds where derived images live and which images a stage could not use.
inline constexpr const char* kBenthicTablesV2 = R"SQL(
CREATE TABLE IF NOT EXISTS image_variants
   (image_id  INTEGER  NOT NULL,
    variant   TEXT     NOT NULL,
    path      TEXT     NOT NULL,
    run_id    INTEGER  NOT NULL,
PRIMARY KEY(image_id, variant),
FOREIGN KEY(image_id) REFERENCES images(image_id),
FOREIGN KEY(run_id) REFERENCES stage_runs(run_id));
CREATE TABLE IF NOT EXISTS image_problems
   (image_id  INTEGER  NOT NULL,
    stage     TEXT     NOT NULL,
    message   TEXT     NOT NULL,
    run_id    INTEGER  NOT NULL,
PRIMARY KEY(image_id, stage),
FOREIGN KEY(image_id) REFERENCES images(image_id));
)SQL";

}  // namespace benthic::schema
