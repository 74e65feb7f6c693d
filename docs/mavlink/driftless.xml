<?xml version="1.0"?>
<!--
  driftless MAVLink dialect: the rotating dual-IMU (DriftLess) unit.

  Generate bindings for any MAVLink tool from this file with the MAVLink project's common.xml
  next to it; docs/mavlink/protocol.md gives the pymavlink mavgen command line.

  Message ids. The three messages use ids 4475904..4475906 (0x444C00..0x444C02, "DL" in the two
  upper bytes of the 24-bit MAVLink 2 id). They are far above every range allocated in the
  mavlink/mavlink repository (all.xml lists common 0..10000 with development inside it, ASLUAV
  8000-8999, uAvionix 10001-10999, ardupilotmega 11000-11999 plus 150-229 from its legacy set,
  icarous 42000-42999, cubepilot 50000s, csAirLink 52000s, storm32 60000-60049, AVSSUAS
  60050-60099), so the dialect can share a link or an all.xml-based ground station without a clash.
  They need MAVLink 2 (ids above 255 do not fit a MAVLink 1 frame); the unit only sends MAVLink 2.

  Command ids. DRIFTLESS_COMMAND values 47800..47804 go in COMMAND_LONG.command. They lie outside
  the MAV_CMD ranges of common (0-39999), ASLUAV (40001-41999), ardupilotmega/icarous (42000-42999)
  and storm32/AVSSUAS (60000+), so no autopilot mistakes them for one of its own commands.

  Units are SI throughout: rad/s, m/s/s, rad, degC, us.
-->
<mavlink>
  <include>common.xml</include>
  <enums>
    <enum name="DRIFTLESS_SAMPLE_FLAGS" bitmask="true">
      <description>Validity of the data in DRIFTLESS_RAW_SAMPLE. A cleared *_FRESH bit means the field repeats the previous reading (the sensor delivered nothing new for this sample) and must not be fed to an estimator as a new measurement.</description>
      <entry value="1" name="DRIFTLESS_SAMPLE_FLAGS_GYRO1_FRESH">
        <description>gyro1 is a new reading from sensor 1.</description>
      </entry>
      <entry value="2" name="DRIFTLESS_SAMPLE_FLAGS_ACCEL1_FRESH">
        <description>accel1 is a new reading from sensor 1.</description>
      </entry>
      <entry value="4" name="DRIFTLESS_SAMPLE_FLAGS_TEMP1_FRESH">
        <description>temp1 is a new reading from sensor 1.</description>
      </entry>
      <entry value="8" name="DRIFTLESS_SAMPLE_FLAGS_GYRO2_FRESH">
        <description>gyro2 is a new reading from sensor 2.</description>
      </entry>
      <entry value="16" name="DRIFTLESS_SAMPLE_FLAGS_ACCEL2_FRESH">
        <description>accel2 is a new reading from sensor 2.</description>
      </entry>
      <entry value="32" name="DRIFTLESS_SAMPLE_FLAGS_TEMP2_FRESH">
        <description>temp2 is a new reading from sensor 2.</description>
      </entry>
      <entry value="64" name="DRIFTLESS_SAMPLE_FLAGS_SENSOR1_SATURATED">
        <description>At least one axis of sensor 1 was at the end of its measurement range.</description>
      </entry>
      <entry value="128" name="DRIFTLESS_SAMPLE_FLAGS_SENSOR2_SATURATED">
        <description>At least one axis of sensor 2 was at the end of its measurement range.</description>
      </entry>
      <entry value="256" name="DRIFTLESS_SAMPLE_FLAGS_SERVOS_SETTLED">
        <description>Both servos had reached and settled at their commanded angles when the sample was taken; samples during a flip have this bit cleared.</description>
      </entry>
    </enum>
    <enum name="DRIFTLESS_OUTPUT_FLAGS" bitmask="true">
      <description>The estimator's flags for one sample, in DRIFTLESS_RAW_SAMPLE.output_flags (per sample) and DRIFTLESS_STATUS.output_flags (latest sample); the same bits as the flags column of corrected.csv.</description>
      <entry value="1" name="DRIFTLESS_OUTPUT_FLAGS_SENSOR1_USED">
        <description>Sensor 1 contributes to the combined output (it is settled, or neither sensor is).</description>
      </entry>
      <entry value="2" name="DRIFTLESS_OUTPUT_FLAGS_SENSOR2_USED">
        <description>Sensor 2 contributes to the combined output.</description>
      </entry>
      <entry value="4" name="DRIFTLESS_OUTPUT_FLAGS_FILTER_UPDATED">
        <description>Both sensors were settled: the bias filters were updated with this sample (unless gated).</description>
      </entry>
      <entry value="8" name="DRIFTLESS_OUTPUT_FLAGS_GYRO_REJECTED">
        <description>The gyro difference failed the chi-square innovation gate and was not used.</description>
      </entry>
      <entry value="16" name="DRIFTLESS_OUTPUT_FLAGS_ACCEL_REJECTED">
        <description>The accelerometer difference failed the chi-square innovation gate and was not used.</description>
      </entry>
      <entry value="32" name="DRIFTLESS_OUTPUT_FLAGS_DEGRADED">
        <description>Neither sensor was settled (start-up or after a filter reset), or the only settled one is held out by the servo watch (SERVO_FAULT): the output uses such data.</description>
      </entry>
      <entry value="64" name="DRIFTLESS_OUTPUT_FLAGS_TIMING_ANOMALY">
        <description>The interval since the previous sample was not positive or more than five nominal periods.</description>
      </entry>
      <entry value="128" name="DRIFTLESS_OUTPUT_FLAGS_FILTER_RECOVERED">
        <description>A run of rejected updates (a bias step, e.g. a shock) made the filter widen its covariance.</description>
      </entry>
      <entry value="256" name="DRIFTLESS_OUTPUT_FLAGS_SERVO_FAULT">
        <description>A servo turned without a command, or came to rest far from its command: its sensor is left out of the output and the filters until it is seen at rest in place again (its sensorN_used bit is clear).</description>
      </entry>
      <entry value="512" name="DRIFTLESS_OUTPUT_FLAGS_BIAS_STEP">
        <description>A bias filter's innovations carry a lasting mean (their whitened exponentially weighted mean over 2 s is beyond chi-square 50): a bias stepped, e.g. after a shock. At the alarm the filter widens its bias sigma by about the step (step_detector.widen, and filter_recovered is set) and re-acquires it within seconds; until the flag clears the output's bias error may be larger than its sigma says.</description>
      </entry>
    </enum>
    <enum name="DRIFTLESS_CALIBRATION_PAGE">
      <description>What became of a board's calibration page in flash at start (firmware/include/driftless/firmware/calibration_page.hpp); a refused page leaves the unit uncalibrated.</description>
      <entry value="0" name="DRIFTLESS_CALIBRATION_PAGE_NOT_USED">
        <description>This unit keeps no calibration page (a Linux board, the simulated unit): its calibration is a file.</description>
      </entry>
      <entry value="1" name="DRIFTLESS_CALIBRATION_PAGE_LOADED">
        <description>The page's calibration is in use (calibration_id is its id).</description>
      </entry>
      <entry value="2" name="DRIFTLESS_CALIBRATION_PAGE_ERASED">
        <description>The page was never written: the unit runs uncalibrated.</description>
      </entry>
      <entry value="3" name="DRIFTLESS_CALIBRATION_PAGE_BAD_MAGIC">
        <description>Refused: the page does not hold a calibration page.</description>
      </entry>
      <entry value="4" name="DRIFTLESS_CALIBRATION_PAGE_BAD_VERSION">
        <description>Refused: a page format version this firmware does not read.</description>
      </entry>
      <entry value="5" name="DRIFTLESS_CALIBRATION_PAGE_BAD_LENGTH">
        <description>Refused: the length does not fit the page or the format.</description>
      </entry>
      <entry value="6" name="DRIFTLESS_CALIBRATION_PAGE_BAD_CRC">
        <description>Refused: the CRC does not match (the page is damaged).</description>
      </entry>
      <entry value="7" name="DRIFTLESS_CALIBRATION_PAGE_BAD_VALUES">
        <description>Refused: a value is not finite.</description>
      </entry>
      <entry value="8" name="DRIFTLESS_CALIBRATION_PAGE_ID_MISMATCH">
        <description>Refused: the stored calibration id is not the id of the values.</description>
      </entry>
    </enum>
    <enum name="DRIFTLESS_SCHEDULE_STATE">
      <description>The four-state rotation schedule (theta1, theta2); the schedule runs 0, 1, 2, 3, 0, ...</description>
      <entry value="0" name="DRIFTLESS_SCHEDULE_STATE_MINUS_MINUS">
        <description>theta1 = -90 deg, theta2 = -90 deg.</description>
      </entry>
      <entry value="1" name="DRIFTLESS_SCHEDULE_STATE_PLUS_MINUS">
        <description>theta1 = +90 deg, theta2 = -90 deg.</description>
      </entry>
      <entry value="2" name="DRIFTLESS_SCHEDULE_STATE_PLUS_PLUS">
        <description>theta1 = +90 deg, theta2 = +90 deg.</description>
      </entry>
      <entry value="3" name="DRIFTLESS_SCHEDULE_STATE_MINUS_PLUS">
        <description>theta1 = -90 deg, theta2 = +90 deg.</description>
      </entry>
    </enum>
    <enum name="DRIFTLESS_COMMAND">
      <description>Commands to the unit, sent in COMMAND_LONG.command (target the unit's system and component id); each is answered with COMMAND_ACK carrying the same command value and a MAV_RESULT. Unused params should be 0.</description>
      <entry value="47800" name="DRIFTLESS_COMMAND_START_ROTATION">
        <description>Start (or resume) the rotation schedule from the current state. No parameters.</description>
      </entry>
      <entry value="47801" name="DRIFTLESS_COMMAND_STOP_ROTATION">
        <description>Stop rotating: the schedule pauses and both servos hold their commanded angles. The filter keeps updating in the held state, which observes only part of the biases; the rest keep their estimates while their sigma grows. No parameters.</description>
      </entry>
      <entry value="47802" name="DRIFTLESS_COMMAND_RESET_FILTER">
        <description>Reset the bias filter to its initial state and covariance. No parameters.</description>
      </entry>
      <entry value="47803" name="DRIFTLESS_COMMAND_SET_HIGHRES_IMU_DECIMATION">
        <description>Send HIGHRES_IMU every param1-th sample (param1: whole number 1..255, 0 stops the stream). Denied (MAV_RESULT_DENIED) if the resulting set of streams does not fit the link.</description>
      </entry>
      <entry value="47804" name="DRIFTLESS_COMMAND_SET_RAW_BIAS_DECIMATION">
        <description>Send DRIFTLESS_RAW_SAMPLE every param1-th sample and DRIFTLESS_BIAS every param2-th sample (whole numbers 1..65535, 0 stops that stream). Denied (MAV_RESULT_DENIED) if the resulting set of streams does not fit the link.</description>
      </entry>
    </enum>
  </enums>
  <messages>
    <message id="4475904" name="DRIFTLESS_RAW_SAMPLE">
      <description>One paired sample of both IMUs with the servo commands and temperatures: everything needed to replay the bias estimator offline. Each vector is in its own sensor frame S_i (not de-rotated); R_i(theta_i) maps S_i to the body frame B.</description>
      <field type="uint64_t" name="time_usec" units="us">Sample timestamp, time since unit boot.</field>
      <field type="uint32_t" name="sample_seq">Sample counter, +1 per paired sample; a gap means samples were lost on the unit or on the link.</field>
      <field type="float[3]" name="gyro1" units="rad/s">Angular rate measured by sensor 1, x y z in S_1.</field>
      <field type="float[3]" name="accel1" units="m/s/s">Specific force measured by sensor 1, x y z in S_1.</field>
      <field type="float[3]" name="gyro2" units="rad/s">Angular rate measured by sensor 2, x y z in S_2.</field>
      <field type="float[3]" name="accel2" units="m/s/s">Specific force measured by sensor 2, x y z in S_2.</field>
      <field type="float" name="cmd_angle1" units="rad">Commanded angle theta_1 of servo 1 about u_1 at sample time.</field>
      <field type="float" name="cmd_angle2" units="rad">Commanded angle theta_2 of servo 2 about u_2 at sample time.</field>
      <field type="float" name="temp1" units="degC">Die temperature of sensor 1.</field>
      <field type="float" name="temp2" units="degC">Die temperature of sensor 2.</field>
      <field type="uint16_t" name="flags" enum="DRIFTLESS_SAMPLE_FLAGS" display="bitmask">Which of the data are fresh and valid.</field>
      <field type="uint16_t" name="output_flags" enum="DRIFTLESS_OUTPUT_FLAGS" display="bitmask">The estimator's flags for this sample (replay recomputes them; a receiver uses them for corrected.csv).</field>
      <extensions/>
      <field type="int16_t" name="sensor2_offset" units="us">Sensor 2's sampling instant minus sensor 1's (time_usec is sensor 1's), from the chips' data-ready edges: the two chips run on their own clocks. The estimator brings both to one instant before differencing them. 0 when not known or when a sensor delivered nothing.</field>
    </message>
    <message id="4475905" name="DRIFTLESS_BIAS">
      <description>Current bias estimate of both IMUs and its one-sigma uncertainty, each in its own sensor frame S_i.</description>
      <field type="uint64_t" name="time_usec" units="us">Timestamp of the estimate, time since unit boot.</field>
      <field type="float[3]" name="gyro_bias1" units="rad/s">Gyro bias of sensor 1, x y z in S_1.</field>
      <field type="float[3]" name="gyro_bias2" units="rad/s">Gyro bias of sensor 2, x y z in S_2.</field>
      <field type="float[3]" name="accel_bias1" units="m/s/s">Accelerometer bias of sensor 1, x y z in S_1.</field>
      <field type="float[3]" name="accel_bias2" units="m/s/s">Accelerometer bias of sensor 2, x y z in S_2.</field>
      <field type="float[3]" name="gyro_bias1_sigma" units="rad/s">One-sigma uncertainty of gyro_bias1 per axis.</field>
      <field type="float[3]" name="gyro_bias2_sigma" units="rad/s">One-sigma uncertainty of gyro_bias2 per axis.</field>
      <field type="float[3]" name="accel_bias1_sigma" units="m/s/s">One-sigma uncertainty of accel_bias1 per axis.</field>
      <field type="float[3]" name="accel_bias2_sigma" units="m/s/s">One-sigma uncertainty of accel_bias2 per axis.</field>
    </message>
    <message id="4475906" name="DRIFTLESS_STATUS">
      <description>Health of the unit: schedule, estimator and sensor counters. Counters count since boot and wrap at 2^32.</description>
      <field type="uint64_t" name="time_usec" units="us">Timestamp, time since unit boot.</field>
      <field type="uint8_t" name="schedule_state" enum="DRIFTLESS_SCHEDULE_STATE">Current state of the rotation schedule (0..3).</field>
      <field type="uint16_t" name="output_flags" enum="DRIFTLESS_OUTPUT_FLAGS" display="bitmask">State of the estimate and the output.</field>
      <field type="uint32_t" name="gyro_updates">Gyro bias filter updates applied.</field>
      <field type="uint32_t" name="accel_updates">Accelerometer bias filter updates applied.</field>
      <field type="uint32_t" name="gyro_rejected_updates">Gyro bias filter updates rejected by the innovation gate.</field>
      <field type="uint32_t" name="accel_rejected_updates">Accelerometer bias filter updates rejected by the innovation gate.</field>
      <field type="uint32_t" name="loop_overruns">Control loop iterations that missed their deadline.</field>
      <field type="uint32_t" name="timing_jitter_max" units="us">Largest deviation of a loop start from its schedule over the last second.</field>
      <field type="uint32_t[2]" name="i2c_errors">Failed I2C transfers, per sensor (index 0: sensor 1).</field>
      <field type="uint32_t[2]" name="fifo_overflows">FIFO overflows (samples lost in the sensor), per sensor.</field>
      <field type="uint32_t[2]" name="sensor_resets">Sensor resets after a fault, per sensor.</field>
      <field type="uint32_t" name="pairing_drops">Samples dropped because the other sensor had no sample to pair with.</field>
      <field type="uint32_t" name="rx_bad_frames">Received MAVLink frames rejected (bad CRC or length).</field>
      <field type="uint32_t" name="rx_unknown_messages">Received MAVLink frames with a message id the unit does not know.</field>
      <field type="uint8_t" name="rotation_enabled">1 while the rotation schedule runs, 0 when stopped.</field>
      <field type="uint32_t" name="tx_frames_dropped">Frames the unit could not queue because the link was full (never silently lost).</field>
      <field type="uint32_t" name="calibration_id">Identifier of the loaded calibration; 0 = uncalibrated.</field>
      <extensions/>
      <field type="uint32_t[2]" name="servo_uncommanded_motions">Times each servo turned without a command (a stall catching up, a slip), per servo (index 0: servo 1).</field>
      <field type="uint32_t[2]" name="servo_misplacements">Times each servo came to rest far from where it was sent, per servo.</field>
      <field type="uint8_t" name="servos_held_out" display="bitmask">Servos whose sensor the servo watch holds out of the output now: bit 0 servo 1, bit 1 servo 2.</field>
      <field type="uint8_t" name="signing" display="bitmask">MAVLink 2 signing: bit 0 the unit signs its stream, bit 1 it obeys only signed commands.</field>
      <field type="uint32_t" name="rx_unauthenticated_commands">Commands refused because they were unsigned, replayed or too old, plus received signed frames of any message whose signature did not match the unit's key.</field>
      <field type="uint32_t" name="starts">Starts of the firmware this one included, as its state folder remembers them; 0 = it keeps no state.</field>
      <field type="uint32_t" name="unclean_starts">Of those, starts after a run that did not end cleanly (stalled and restarted, crashed, killed, power lost).</field>
      <field type="uint32_t" name="servo_errors">Servo commands the PWM output did not take (the PCA9685 not answering, a sysfs PWM write failing); each is tried again.</field>
      <field type="uint32_t" name="pwm_i2c_errors">Failed I2C transfers to the PCA9685.</field>
      <field type="uint32_t" name="pwm_restarts">Times the PCA9685 was found to have lost its configuration (a brown-out) and was set up again.</field>
      <field type="uint32_t" name="data_ready_timeouts">Times no data-ready edge came within three sample periods on either sensor's line (a dead INT line); the unit then reads on its own clock, and times the samples from the reads.</field>
      <field type="uint32_t" name="data_ready_spurious">Data-ready edges off the sample grid, which no sample raised (crosstalk, a loose wire); ignored.</field>
      <field type="uint32_t" name="clock_steps">Times the unit's clock jumped ahead or went back against its sensors' sampling; the stream's time was re-based so that it runs on evenly.</field>
      <field type="uint32_t[2]" name="samples_timed_by_read">Samples, per sensor, whose instant no data-ready edge gave (an edge while the chip latched its FIFO count, a missing edge, a dead line): timed from the FIFO read alone, up to a period off. A couple of per cent on a healthy line; all of them on a dead one.</field>
      <field type="uint8_t" name="calibration_page" enum="DRIFTLESS_CALIBRATION_PAGE">What became of the board's calibration page at start; 0 on a unit that keeps none.</field>
    </message>
  </messages>
</mavlink>
