<!-- MALFORMED: StackSize -1e12 is a whole number outside the range of int (line 9). The first error must name line 9. -->
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10" ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0" TimeLimit="0.01" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" DistanceTravelledBodyID="Ball" FitnessType="DistanceTravelled"/>
<ENVIRONMENT Plane="0 0 1 0"/>
<BODY ID="Ball" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<BODY ID="Arm" Mass="1" MOI="0.1 0.1 0.1 0 0 0" Position="0.5 0 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Ball" Origin="Ball 0 0 0.1" InsertionBodyID="Arm" Insertion="Arm -0.1 0 0" PCA="0.001" FibreLength="0.1" ForcePerUnitArea="300000" VMaxFactor="8" ActivationK="0.17"/>
<DRIVER ID="Drive" Type="StackedBoxCar" TargetID="Flexor" StackSize="-1e12" CycleTimes="1 1" Delays="0 0.5" Widths="0.2 0.2" Heights="1 1"/>
</GAITSYMODE>
