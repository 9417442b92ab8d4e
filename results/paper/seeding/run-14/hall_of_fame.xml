<?xml version="1.0" encoding="UTF-8"?>
<hall_of_fame version="1" size="10" aggregate="mean">
  <entry stage="2" rank="0" fitness="68.10005674930613" generation="20" index="162" scene="corridor" terrain="rough" map_seed="2045452089021782515" trial_seeds="599310837969216962">
    <genome version="2">
      <lrf orientation="241" range="190" threshold="58" />
      <horizontal>
        <add>
          <mul>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <sub>
              <mul>
                <cos>
                  <time />
                </cos>
                <mul>
                  <pi />
                  <time />
                </mul>
              </mul>
              <cos>
                <div>
                  <pi />
                  <lrf />
                </div>
              </cos>
            </sub>
          </mul>
          <sin>
            <add>
              <time />
              <cos>
                <pi />
              </cos>
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sub>
          <mul>
            <const value="0.6070163314189596" />
            <adf />
          </mul>
          <mul>
            <lrf />
            <segment_id />
          </mul>
        </sub>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="1" fitness="62.193577220050706" generation="29" index="104" scene="corridor" terrain="rough" map_seed="9019351223364745345" trial_seeds="11930855500821302088">
    <genome version="2">
      <lrf orientation="241" range="187" threshold="55" />
      <horizontal>
        <add>
          <mul>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <cos>
              <time />
            </cos>
          </mul>
          <sin>
            <add>
              <time />
              <cos>
                <pi />
              </cos>
            </add>
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sin>
            <sin>
              <adf />
            </sin>
          </sin>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="2" fitness="61.931618261921024" generation="13" index="153" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15372926467337814049">
    <genome version="2">
      <lrf orientation="76" range="190" threshold="13" />
      <horizontal>
        <mul>
          <sub>
            <pi />
            <segment_id />
          </sub>
          <cos>
            <time />
          </cos>
        </mul>
      </horizontal>
      <vertical>
        <div>
          <sub>
            <lrf />
            <pi />
          </sub>
          <lrf />
        </div>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="3" fitness="56.623418794084564" generation="13" index="89" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15372926467337814049">
    <genome version="2">
      <lrf orientation="241" range="190" threshold="94" />
      <horizontal>
        <add>
          <mul>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <cos>
              <time />
            </cos>
          </mul>
          <div>
            <sin>
              <const value="1.9405434919613427" />
            </sin>
            <sin>
              <div>
                <time />
                <const value="1.8388962077850188" />
              </div>
            </sin>
          </div>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="4" fitness="56.37090462109794" generation="31" index="28" scene="corridor" terrain="rough" map_seed="3361302182529593499" trial_seeds="991159961830525049">
    <genome version="2">
      <lrf orientation="201" range="187" threshold="55" />
      <horizontal>
        <add>
          <mul>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <sin>
              <add>
                <time />
                <cos>
                  <pi />
                </cos>
              </add>
            </sin>
          </mul>
          <add>
            <lrf />
            <sin>
              <time />
            </sin>
          </add>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="5" fitness="54.27989147912162" generation="8" index="184" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="16661284734676006629">
    <genome version="2">
      <lrf orientation="2" range="179" threshold="160" />
      <horizontal>
        <add>
          <mul>
            <lrf />
            <lrf />
          </mul>
          <mul>
            <cos>
              <add>
                <const value="0.3248576056069661" />
                <lrf />
              </add>
            </cos>
            <sub>
              <mul>
                <cos>
                  <time />
                </cos>
                <mul>
                  <pi />
                  <time />
                </mul>
              </mul>
              <cos>
                <mul>
                  <const value="0.02384373215277824" />
                  <const value="1.178797470943643" />
                </mul>
              </cos>
            </sub>
          </mul>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <add>
              <segment_id />
              <time />
            </add>
            <sub>
              <const value="0.58754076013417" />
              <adf />
            </sub>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="6" fitness="53.27927641354723" generation="10" index="76" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="9115493446244201439">
    <genome version="2">
      <lrf orientation="154" range="199" threshold="58" />
      <horizontal>
        <div>
          <sin>
            <const value="1.9405434919613427" />
          </sin>
          <sin>
            <div>
              <time />
              <const value="1.8388962077850188" />
            </div>
          </sin>
        </div>
      </horizontal>
      <vertical>
        <sin>
          <adf />
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="7" fitness="51.971317305164405" generation="13" index="0" scene="corridor" terrain="smooth" map_seed="1" trial_seeds="15372926467337814049">
    <genome version="2">
      <lrf orientation="2" range="187" threshold="58" />
      <horizontal>
        <add>
          <mul>
            <lrf />
            <lrf />
          </mul>
          <sin>
            <time />
          </sin>
        </add>
      </horizontal>
      <vertical>
        <sin>
          <sub>
            <add>
              <segment_id />
              <time />
            </add>
            <sin>
              <cos>
                <sub>
                  <pi />
                  <lrf />
                </sub>
              </cos>
            </sin>
          </sub>
        </sin>
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="8" fitness="51.570403105295284" generation="35" index="10" scene="corridor" terrain="rough" map_seed="6947366088723498659" trial_seeds="6158403664272689699">
    <genome version="2">
      <lrf orientation="201" range="187" threshold="55" />
      <horizontal>
        <add>
          <mul>
            <sub>
              <pi />
              <segment_id />
            </sub>
            <cos>
              <time />
            </cos>
          </mul>
          <add>
            <lrf />
            <sin>
              <time />
            </sin>
          </add>
        </add>
      </horizontal>
      <vertical>
        <adf />
      </vertical>
    </genome>
  </entry>
  <entry stage="2" rank="9" fitness="50.49885080967551" generation="25" index="166" scene="corridor" terrain="rough" map_seed="4220099436890391252" trial_seeds="12902848643061626981">
    <genome version="2">
      <lrf orientation="10" range="229" threshold="97" />
      <horizontal>
        <div>
          <lrf />
          <const value="1.6925134873626086" />
        </div>
      </horizontal>
      <vertical>
        <sin>
          <mul>
            <cos>
              <time />
            </cos>
            <segment_id />
          </mul>
        </sin>
      </vertical>
    </genome>
  </entry>
</hall_of_fame>
